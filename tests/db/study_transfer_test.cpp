// A study that travels: exported from one store and imported into another
// (empty or not), idempotently, with its results' every column, and with
// the solver version of each finished case kept.
#include <gtest/gtest.h>

#include "temp_db.hpp"
#include "wecopt/db/sqlite.hpp"
#include "wecopt/db/store.hpp"

namespace wecopt::db {
namespace {

NewStudy three_cases(const std::string& key) {
  NewStudy s;
  s.name = "travelling";
  s.kind = "grid";
  s.spec = {{"name", "travelling"}, {"method", {{"kind", "grid"}}}};
  s.idempotency_key = key;
  s.request_hash = "body-" + key;
  for (const char* h : {"a", "b", "c"}) s.cases.push_back({std::string("case-") + h, {{"source", h}}, h, 2.0});
  return s;
}

// Runs the next queued case to success; its figure is 10 x its position + 1.
void finish_next(Store& s) {
  auto c = s.claim_next_case();
  ASSERT_TRUE(c);
  s.finish_case(c->id, {{{"eei", 10.0 * c->position + 1}, {"power", 2.5}},
                        {{"results.h5", "cases/" + std::to_string(c->id) + "/results.h5", 42, "ab"}},
                        1.5});
}

struct Totals {
  int studies = 0, cases = 0, results = 0, artifacts = 0;
  bool operator==(const Totals&) const = default;
};
Totals totals(const std::string& path) {
  Connection c(path);
  Totals t;
  for (auto [table, n] : {std::pair{"studies", &t.studies}, {"cases", &t.cases}, {"results", &t.results},
                          {"artifacts", &t.artifacts}}) {
    Statement s(c, std::string("SELECT COUNT(*) FROM ") + table);
    s.step();
    *n = static_cast<int>(s.integer(0));
  }
  return t;
}

// Two of three cases finished, the third queued.
nlohmann::json export_mid_study(const std::string& path, const std::string& version = "v1") {
  Store a(path, version);
  const auto id = a.create_study(three_cases("key-1")).study_id;
  finish_next(a);
  finish_next(a);
  return *a.export_study(id);
}

}  // namespace

TEST(StudyTransfer, ExportCarriesSpecCasesResultsAndArtifactMetadataInAFixedOrder) {
  test::TempDb tmp;
  const auto doc = export_mid_study(tmp.path());
  EXPECT_EQ(doc["format"], study_export_format);
  EXPECT_EQ(doc["study"]["key"], "key-1");
  EXPECT_EQ(doc["study"]["spec"]["method"]["kind"], "grid");
  ASSERT_EQ(doc["cases"].size(), 3u);
  const auto& first = doc["cases"][0];
  EXPECT_EQ(first["position"], 0);
  EXPECT_EQ(first["case_hash"], "a");
  EXPECT_EQ(first["solver_version"], "v1");
  EXPECT_EQ(first["state"], "succeeded");
  EXPECT_EQ(first["case"]["source"], "a");
  EXPECT_EQ(first["results"]["eei"]["value"], 1.0);
  EXPECT_EQ(first["artifacts"]["results.h5"]["sha256"], "ab");
  EXPECT_EQ(doc["cases"][2]["state"], "queued");
  EXPECT_TRUE(doc["cases"][2]["results"].empty());
  // The same study exported again: the same bytes.
  Store a(tmp.path(), "v1");
  EXPECT_EQ(a.export_study(1)->dump(1), doc.dump(1));
  EXPECT_FALSE(a.export_study(99));
}

TEST(StudyTransfer, ImportIntoAnEmptyStoreKeepsTheStudyAndQueuesOnlyTheUnfinished) {
  test::TempDb from, to;
  const auto doc = export_mid_study(from.path());
  Store b(to.path(), "v1");
  const ImportSummary s = b.import_study(doc);
  EXPECT_TRUE(s.study_added);
  EXPECT_EQ(s.cases_added, 3);
  EXPECT_EQ(s.cases_to_run, 1);
  EXPECT_EQ(s.cache_answers, 0);
  EXPECT_EQ(s.finished_by_solver_version.at("v1"), 2);
  auto study = b.study(s.study_id);
  EXPECT_EQ(study->counts.succeeded, 2);
  EXPECT_EQ(study->counts.queued, 1);
  const auto cases = b.list_cases(s.study_id, {}).cases;
  EXPECT_EQ(cases[1].results.at("eei"), 11.0);
  EXPECT_EQ(cases[1].attempts, 1);
  // The artifact's file is on the other machine: its row names a place no case here writes.
  const auto c0 = b.case_by_id(cases[0].id);
  ASSERT_EQ(c0->artifacts.size(), 1u);
  EXPECT_EQ(c0->artifacts[0].path.rfind("imported/", 0), 0u) << c0->artifacts[0].path;
  // The same study submitted here (its key) is the imported one, and only
  // the queued case is handed to a worker.
  EXPECT_TRUE(b.create_study(three_cases("key-1")).replayed);
  auto next = b.claim_next_case();
  ASSERT_TRUE(next);
  EXPECT_EQ(next->case_hash, "c");
  EXPECT_FALSE(b.claim_next_case());
  // Exported again from here: the same cases, results and states.
  const auto again = *b.export_study(s.study_id);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(again["cases"][i]["results"], doc["cases"][i]["results"]);
    EXPECT_EQ(again["cases"][i]["finished_at"], doc["cases"][i]["finished_at"]);
  }
}

TEST(StudyTransfer, ImportingTwiceAddsNothing) {
  test::TempDb from, to;
  const auto doc = export_mid_study(from.path());
  Store b(to.path(), "v1");
  b.import_study(doc);
  const Totals once = totals(to.path());
  const ImportSummary s = b.import_study(doc);
  EXPECT_FALSE(s.study_added);
  EXPECT_EQ(s.cases_added, 0);
  EXPECT_EQ(s.cases_unchanged, 3);
  EXPECT_EQ(totals(to.path()), once);
}

TEST(StudyTransfer, ALaterExportCompletesTheCasesTheStoreHadNotFinished) {
  test::TempDb from, to;
  const auto early = export_mid_study(from.path());
  Store b(to.path(), "v1");
  b.import_study(early);
  nlohmann::json later = early;  // the third case finished on the first machine since
  later["cases"][2]["state"] = "succeeded";
  later["cases"][2]["results"] = {{"eei", {{"value", 21.0}}}};
  const ImportSummary s = b.import_study(later);
  EXPECT_EQ(s.cases_completed, 1);
  EXPECT_EQ(s.cases_unchanged, 2);
  EXPECT_EQ(s.cases_to_run, 0);
  EXPECT_EQ(b.list_cases(s.study_id, {}).cases[2].results.at("eei"), 21.0);
  // An export whose case at a position is another case is refused whole.
  later["cases"][1]["case_hash"] = "z";
  const Totals before = totals(to.path());
  try {
    b.import_study(later);
    FAIL() << "imported a study whose cases differ from the store's";
  } catch (const ImportError& e) {
    EXPECT_NE(std::string(e.what()).find("/cases/1/case_hash"), std::string::npos) << e.what();
  }
  EXPECT_EQ(totals(to.path()), before);
}

TEST(StudyTransfer, AFinishedCaseTheStoreHasRunAlreadyIsAnAnswerFromThatRun) {
  test::TempDb from, to;
  const auto doc = export_mid_study(from.path());
  Store b(to.path(), "v1");
  NewStudy other = three_cases("key-2");
  other.cases.resize(1);  // case "a" alone, run here
  other.name = "run here first";
  b.create_study(other);
  finish_next(b);
  const ImportSummary s = b.import_study(doc);
  EXPECT_EQ(s.cache_answers, 1);
  const auto a = b.list_cases(s.study_id, {}).cases[0];
  ASSERT_TRUE(a.cached_from);
  EXPECT_EQ(*a.cached_from, 1);
  EXPECT_FALSE(b.list_cases(s.study_id, {}).cases[1].cached_from);
}

TEST(StudyTransfer, AFigureColumnALaterMigrationAddsTravelsWithoutCodeNamingIt) {
  test::TempDb from, to, older;
  // A standard error beside each figure, as a migration could add it.
  for (const auto* db : {&from, &to}) {
    { Store migrated(db->path(), "v1"); }
    Connection(db->path()).exec("ALTER TABLE results ADD COLUMN standard_error REAL");
  }
  nlohmann::json doc;
  {
    Store a(from.path(), "v1");
    const auto id = a.create_study(three_cases("key-1")).study_id;
    finish_next(a);
    Connection c(from.path());
    c.exec("UPDATE results SET standard_error = 0.25 WHERE name = 'eei'");
    doc = *a.export_study(id);
  }
  EXPECT_EQ(doc["cases"][0]["results"]["eei"]["standard_error"], 0.25);
  EXPECT_TRUE(doc["cases"][0]["results"]["power"]["standard_error"].is_null());
  Store b(to.path(), "v1");
  b.import_study(doc);
  EXPECT_EQ((*b.export_study(1))["cases"][0]["results"], doc["cases"][0]["results"]);
  // A store without that column says which field it cannot take, and takes nothing.
  Store c(older.path(), "v1");
  try {
    c.import_study(doc);
    FAIL() << "imported a column the store does not have";
  } catch (const ImportError& e) {
    EXPECT_NE(std::string(e.what()).find("/cases/0/results/eei/standard_error"), std::string::npos) << e.what();
  }
  EXPECT_EQ(totals(older.path()).studies, 0);
}

TEST(StudyTransfer, CasesOfAnotherSolverVersionAnswerOtherStudiesOnlyWhenAccepted) {
  test::TempDb from, to;
  const auto doc = export_mid_study(from.path(), "v1");
  Store b(to.path(), "v2");
  const ImportSummary s = b.import_study(doc);
  EXPECT_EQ(s.finished_by_solver_version.at("v1"), 2);
  EXPECT_EQ(b.list_cases(s.study_id, {}).cases[0].solver_version, "v1");  // who ran it
  NewStudy other = three_cases("key-2");
  other.cases.resize(1);
  const auto strict = b.create_study(other).study_id;
  EXPECT_EQ(b.study(strict)->counts.queued, 1) << "a v1 result answered a v2 case";
  b.accept_solver_versions({"v1"});
  other.idempotency_key = "key-3";
  const auto accepting = b.create_study(other).study_id;
  const auto answered = b.list_cases(accepting, {}).cases[0];
  EXPECT_EQ(answered.state, CaseState::succeeded);
  EXPECT_EQ(answered.solver_version, "v1");
  EXPECT_EQ(answered.results.at("eei"), 1.0);
  ASSERT_TRUE(answered.cached_from);
}

// What `wecopt validate --report-only` reads: the cache's answer for a
// hash, found without claiming or writing anything.
TEST(StudyTransfer, AFinishedCaseIsFoundByItsHashUnderThisOrAnAcceptedVersionWithoutWriting) {
  test::TempDb db;
  export_mid_study(db.path(), "v1");  // cases a and b succeeded, c queued
  const Totals before = totals(db.path());
  {
    Store same(db.path(), "v1");
    const auto a = same.finished_case("a");
    ASSERT_TRUE(a);
    EXPECT_EQ(a->state, CaseState::succeeded);
    EXPECT_EQ(a->results.at("eei"), 1.0);
    ASSERT_EQ(a->artifacts.size(), 1u);
    EXPECT_FALSE(same.finished_case("c")) << "a queued case is not finished";
    EXPECT_FALSE(same.finished_case("nowhere"));
  }
  Store newer(db.path(), "v2");
  EXPECT_FALSE(newer.finished_case("a")) << "another version's result without --accept-solver";
  newer.accept_solver_versions({"v1"});
  const auto accepted = newer.finished_case("b");
  ASSERT_TRUE(accepted);
  EXPECT_EQ(accepted->solver_version, "v1");
  EXPECT_EQ(totals(db.path()), before);
  EXPECT_EQ(newer.case_counts().queued, 1);
}

TEST(StudyTransfer, ABadDocumentIsRefusedNamingEveryField) {
  test::TempDb from, to;
  auto doc = export_mid_study(from.path());
  Store b(to.path(), "v1");
  auto message = [&](const nlohmann::json& d) {
    try {
      b.import_study(d);
    } catch (const ImportError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({{"format", "something-else/1"}}).find("/format"), std::string::npos);
  doc["cases"][1]["state"] = "half-done";
  doc["cases"][2].erase("case_hash");
  const std::string m = message(doc);
  EXPECT_NE(m.find("/cases/1/state"), std::string::npos) << m;
  EXPECT_NE(m.find("/cases/2/case_hash: missing"), std::string::npos) << m;
  EXPECT_EQ(totals(to.path()).studies, 0);
}

}  // namespace wecopt::db
