// A study survives its server being killed: the restarted server resumes
// it, finished cases answer their designs from the store, and nothing that
// had finished runs again (counted by each case's attempts).
#include <gtest/gtest.h>

#include <signal.h>

#include "child_server.hpp"
#include "tank_studies.hpp"

namespace wecopt::server {
using namespace test;

namespace {

std::vector<std::string> serve_args(const TempDir& dir) {
  return {"--db", (dir.path() / "s.db").string(), "--data", (dir.path() / "data").string(),
          "--port", "0", "--workers", "1", "--threads-per-case", "1", "--checkpoint-interval", "0.2"};
}

}  // namespace

TEST(StudyResume, KilledServerResumesTheStudyAndRerunsNothingFinished) {
  TempDir dir;
  // Six cases of 0.2 s on one worker: the kill comes mid-study.
  const auto study = tank_grid("resume me", 0.2);
  std::int64_t id = 0;
  std::map<std::int64_t, nlohmann::json> finished_before;  // case id -> its row at the kill
  {
    ChildServer first(serve_args(dir));
    httplib::Client c("127.0.0.1", first.port());
    id = submit(c, study);
    ASSERT_GT(id, 0);
    ASSERT_TRUE(wait_until([&] { return study_view(c, id)["counts"]["succeeded"] >= 2; }, 60));
    EXPECT_EQ(first.signal_and_wait(SIGKILL), 128 + SIGKILL);
    // Read after the kill, from a fresh server below: what finished stays.
  }
  ChildServer second(serve_args(dir));
  httplib::Client c("127.0.0.1", second.port());
  nlohmann::json s = study_view(c, id);
  for (const auto& k : s["cases"])
    if (k["state"] == "succeeded") finished_before[k["id"]] = k;
  ASSERT_GE(finished_before.size(), 2u);
  ASSERT_TRUE(wait_until([&] { return driver_done(s = study_view(c, id)); }, 120)) << s.dump(1);

  EXPECT_EQ(s["driver_state"], "finished");
  EXPECT_EQ(s["state"], "succeeded");
  // Six designs, six cases: the replayed designs found their cases.
  EXPECT_EQ(s["history"].size(), 6u);
  EXPECT_EQ(s["counts"]["total"], 6);
  int attempts = 0;
  for (const auto& k : s["cases"]) {
    attempts += k["attempts"].get<int>();
    if (auto it = finished_before.find(k["id"]); it != finished_before.end()) {
      EXPECT_EQ(k["attempts"], it->second["attempts"]) << "case " << k["id"] << " ran again";
      EXPECT_EQ(k["finished_at"], it->second["finished_at"]);
    }
  }
  // At most the one case running at the kill took a second attempt.
  EXPECT_LE(attempts, 7);
  EXPECT_DOUBLE_EQ(s["best"]["variables"]["depth"].get<double>(), 0.3);
}

}  // namespace wecopt::server
