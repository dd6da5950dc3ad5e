// Crash safety with a real server process: SIGKILL during a run, restart,
// and the case resumes from its checkpoint; SIGTERM checkpoints and queues.
#include <gtest/gtest.h>

#include "child_server.hpp"
#include "test_server.hpp"
#include "wecopt/db/store.hpp"
#include "wecopt/solver/run.hpp"

namespace wecopt::server {
using namespace test;

namespace {

// Long enough to be killed in the middle (a few seconds of wall time on
// one thread), short enough to finish in a test.
constexpr double long_run_end_time = 1.5;

std::vector<std::string> serve_args(const TempDir& dir) {
  return {"--db", (dir.path() / "test.db").string(), "--data", (dir.path() / "data").string(),
          "--port", "0", "--workers", "1", "--threads-per-case", "1",
          "--checkpoint-interval", "0.3"};
}

httplib::Client client_for(int port) {
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(30, 0);
  return c;
}

// Waits until the case runs and has written a checkpoint, and returns its id.
std::int64_t wait_for_checkpoint(httplib::Client& c, std::int64_t study, const TempDir& dir) {
  std::int64_t case_id = -1;
  EXPECT_TRUE(wait_until([&] {
    auto s = get_json(c, "/api/v1/studies/" + std::to_string(study));
    if (!s.is_object() || s["cases"].empty() || s["cases"][0]["state"] != "running") return false;
    case_id = s["cases"][0]["id"].get<std::int64_t>();
    return std::filesystem::exists(dir.path() / "data" / "cases" / std::to_string(case_id) / "checkpoint.bin") &&
           s["cases"][0]["sim_time"].get<double>() > 0;
  }, 60));
  return case_id;
}

}  // namespace

TEST(Process, KilledServerResumesTheCaseFromItsCheckpointAfterRestart) {
  TempDir dir;
  std::int64_t study = 0, case_id = 0;
  double progress_at_kill = 0;
  {
    ChildServer server(serve_args(dir));
    auto c = client_for(server.port());
    study = submit(c, study_of("crash", {tiny_case(long_run_end_time, "crash")}));
    ASSERT_GT(study, 0);
    case_id = wait_for_checkpoint(c, study, dir);
    progress_at_kill = get_json(c, "/api/v1/cases/" + std::to_string(case_id))["progress"];
    EXPECT_EQ(server.signal_and_wait(SIGKILL), 128 + SIGKILL);
  }
  ASSERT_LT(progress_at_kill, 1.0) << "the case finished before the kill: make it longer";
  ChildServer server(serve_args(dir));
  auto c = client_for(server.port());
  ASSERT_TRUE(wait_until([&] { return study_finished(c, study); }, 120));
  auto kase = get_json(c, "/api/v1/cases/" + std::to_string(case_id));
  EXPECT_EQ(kase["state"], "succeeded") << kase.dump(2);
  EXPECT_EQ(kase["attempts"], 2);  // the killed one and the resumed one
  EXPECT_EQ(kase["resumes"], 1);
  EXPECT_FALSE(kase["results"].empty());
  auto summary = c.Get(("/api/v1/cases/" + std::to_string(case_id) + "/artifacts/summary.json").c_str());
  ASSERT_EQ(summary->status, 200);
  EXPECT_EQ(nlohmann::json::parse(summary->body)["resumed"], true);  // the solver's own account
  std::cout << "[ measured ] killed at progress " << progress_at_kill << ", resumed and finished\n";
}

TEST(Process, SigtermCheckpointsRunningCasesAndQueuesThemAgain) {
  TempDir dir;
  std::int64_t study = 0, case_id = 0;
  {
    ChildServer server(serve_args(dir));
    auto c = client_for(server.port());
    study = submit(c, study_of("stop", {tiny_case(long_run_end_time, "stop")}));
    case_id = wait_for_checkpoint(c, study, dir);
    EXPECT_EQ(server.signal_and_wait(SIGTERM), 0);  // a clean exit
  }
  {
    db::Store store((dir.path() / "test.db").string(), solver_version());
    auto kase = store.case_by_id(case_id);
    EXPECT_EQ(kase->state, db::CaseState::queued);
    EXPECT_EQ(kase->attempts, 0);  // shutdown is not a failed attempt
  }
  ChildServer server(serve_args(dir));
  auto c = client_for(server.port());
  ASSERT_TRUE(wait_until([&] { return study_finished(c, study); }, 120));
  auto kase = get_json(c, "/api/v1/cases/" + std::to_string(case_id));
  EXPECT_EQ(kase["state"], "succeeded");
  EXPECT_EQ(kase["resumes"], 1);
}

}  // namespace wecopt::server
