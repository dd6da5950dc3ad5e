#include <gtest/gtest.h>

#include "temp_db.hpp"
#include "wecopt/db/migrations.hpp"
#include "wecopt/db/sqlite.hpp"
#include "wecopt/db/store.hpp"

namespace wecopt::db {

TEST(Migrations, AreNumberedConsecutivelyFromOne) {
  int expected = 1;
  for (const Migration& m : migrations()) {
    EXPECT_EQ(m.version, expected++) << m.description;
    EXPECT_FALSE(m.sql.empty());
  }
  EXPECT_EQ(latest_schema_version(), expected - 1);
}

TEST(Migrations, FreshDatabaseReachesTheLatestVersionWithEveryTable) {
  test::TempDb tmp;
  Connection c(tmp.path());
  EXPECT_EQ(schema_version(c), 0);
  migrate(c);
  EXPECT_EQ(schema_version(c), latest_schema_version());
  for (const char* table : {"studies", "cases", "results", "artifacts", "clock"}) {
    Statement s(c, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?");
    s.bind(1, table).step();
    EXPECT_EQ(s.integer(0), 1) << table;
  }
}

TEST(Migrations, ApplyStepByStepAndAreNotReapplied) {
  test::TempDb tmp;
  Connection c(tmp.path());
  for (int v = 1; v <= latest_schema_version(); ++v) {
    migrate(c, v);
    EXPECT_EQ(schema_version(c), v);
  }
  // A second run must be a no-op: re-running CREATE TABLE would throw.
  EXPECT_NO_THROW(migrate(c));
  EXPECT_EQ(schema_version(c), latest_schema_version());
}

TEST(Migrations, RefuseADatabaseFromANewerBuild) {
  test::TempDb tmp;
  {
    Connection c(tmp.path());
    migrate(c);
    c.exec("PRAGMA user_version = " + std::to_string(latest_schema_version() + 1));
  }
  Connection c(tmp.path());
  try {
    migrate(c);
    FAIL() << "expected DatabaseError";
  } catch (const DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
  }
}

TEST(Connection, UsesWalAndForeignKeys) {
  test::TempDb tmp;
  Connection c(tmp.path());
  Statement wal(c, "PRAGMA journal_mode");
  wal.step();
  EXPECT_EQ(wal.text(0), "wal");
  Statement fk(c, "PRAGMA foreign_keys");
  fk.step();
  EXPECT_EQ(fk.integer(0), 1);
}

TEST(Transaction, RollsBackUnlessCommitted) {
  test::TempDb tmp;
  Connection c(tmp.path());
  c.exec("CREATE TABLE t (x INTEGER)");
  {
    Transaction t(c, Transaction::Mode::write);
    c.exec("INSERT INTO t VALUES (1)");
  }
  {
    Transaction t(c, Transaction::Mode::write);
    c.exec("INSERT INTO t VALUES (2)");
    t.commit();
  }
  Statement s(c, "SELECT group_concat(x) FROM t");
  s.step();
  EXPECT_EQ(s.text(0), "2");
}

TEST(Store, OpeningTwiceKeepsTheData) {
  test::TempDb tmp;
  std::int64_t id = 0;
  {
    Store s(tmp.path(), "v1");
    NewStudy st;
    st.name = "kept";
    st.cases.push_back({"a", {{"dx", 0.01}}, "h1", 1.0});
    id = s.create_study(st).study_id;
  }
  Store s(tmp.path(), "v1");
  auto r = s.study(id);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->name, "kept");
  EXPECT_EQ(r->counts.queued, 1);
}

}  // namespace wecopt::db
