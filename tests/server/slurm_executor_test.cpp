// The slurm executor against a real Slurm: a one-node cluster on this
// machine (scripts/slurm-local.sh), `wecopt sim` on the node, the data
// folder shared because it is the same disk. Skipped, saying why, only
// when Slurm cannot start here.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <set>

#include "test_server.hpp"
#include "wecopt/db/store.hpp"
#include "wecopt/solver/run.hpp"

namespace wecopt::server {
using namespace test;

namespace {

std::string shell(const std::string& command, int* exit_code = nullptr) {
  std::string out;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return "cannot run " + command;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  if (exit_code) *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

void use_slurm(ServiceOptions& o) {
  o.executor.kind = "slurm";
  o.executor.slurm.wecopt_binary = WECOPT_CLI_BINARY;
  o.executor.slurm.cpus_per_case = 1;
  o.executor.slurm.poll_interval = 0.2;
  o.executor.slurm.time_limit = "00:05:00";
}

db::CaseRecord stored_case(const TempDir& dir, std::int64_t case_id) {
  db::Store store((dir.path() / "test.db").string(), solver_version(), 1);
  return *store.case_by_id(case_id);
}

std::string slurm_state_of(const std::string& job_id) {
  std::string s = shell("squeue --noheader --states=all --jobs=" + job_id + " --format=%T");
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

class SlurmExecutorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    int rc = 0;
    start_output_ = shell(std::string(WECOPT_SOURCE_DIR) + "/scripts/slurm-local.sh start", &rc);
    ready_ = rc == 0;
    std::cout << "[ slurm    ] " << start_output_;
  }
  void SetUp() override {
    if (!ready_) GTEST_SKIP() << "Slurm cannot start on this machine: " << start_output_;
  }
  static inline bool ready_ = false;
  static inline std::string start_output_;
};

}  // namespace

TEST_F(SlurmExecutorTest, StudyRunsToCompletionWithResultsInSqlite) {
  TempDir dir;
  const auto t0 = std::chrono::steady_clock::now();
  std::int64_t study = 0;
  {
    RunningService service(dir.path(), 1, use_slurm);
    auto c = service.client();
    const auto health = get_json(c, "/api/v1/health");
    EXPECT_EQ(health["executor"], "slurm") << health.dump();
    study = submit(c, study_of("on slurm", {tiny_case(0.05, "a"), tiny_case(0.08, "b")}));
    ASSERT_GT(study, 0);
    ASSERT_TRUE(wait_until([&] { return study_finished(c, study); }, 90));
    EXPECT_EQ(get_json(c, "/api/v1/studies/" + std::to_string(study))["state"], "succeeded");
    service.stop();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  db::Store store((dir.path() / "test.db").string(), solver_version(), 1);
  const auto cases = store.list_cases(study, {}).cases;
  ASSERT_EQ(cases.size(), 2u);
  for (const auto& listed : cases) {
    const auto k = *store.case_by_id(listed.id);
    EXPECT_EQ(k.state, db::CaseState::succeeded) << k.error.value_or("");
    ASSERT_TRUE(k.job_id.has_value());
    EXPECT_EQ(k.job_state.value_or(""), "COMPLETED");
    EXPECT_EQ(k.attempts, 1);
    EXPECT_FALSE(k.results.empty()) << "no figures ingested from summary.json";
    EXPECT_DOUBLE_EQ(k.sim_time, k.end_time);
    std::set<std::string> files;
    for (const auto& a : k.artifacts) files.insert(a.name);
    EXPECT_TRUE(files.count("results.h5") && files.count("summary.json") && files.count("slurm.log"))
        << "artifacts of case " << k.id;
    // The node's own account: sim ran under the Slurm job the store names.
    const auto log = read_text(dir.path() / "data" / "cases" / std::to_string(k.id) / "slurm.log");
    EXPECT_NE(log.find("wecopt: job " + *k.job_id + " on"), std::string::npos) << log;
  }
  std::cout << "[ measured ] 2 cases through Slurm, submit to both ingested: " << seconds << " s\n";
}

TEST_F(SlurmExecutorTest, CancellingAStudyScancelsItsRunningJob) {
  TempDir dir;
  RunningService service(dir.path(), 1, use_slurm);
  auto c = service.client();
  const std::int64_t study = submit(c, study_of("cancel me", {tiny_case(20.0, "long")}));
  ASSERT_GT(study, 0);
  std::int64_t case_id = -1;
  // Running on the node, with progress read from the file sim keeps.
  ASSERT_TRUE(wait_until([&] {
    const auto s = get_json(c, "/api/v1/studies/" + std::to_string(study));
    if (!s.is_object() || s["cases"].empty()) return false;
    const auto& k = s["cases"][0];
    case_id = k["id"].get<std::int64_t>();
    return k.contains("job") && k["job"]["state"] == "RUNNING" && k["sim_time"].get<double>() > 0;
  }, 60));
  const std::string job_id = stored_case(dir, case_id).job_id.value_or("");
  ASSERT_FALSE(job_id.empty());
  const auto t0 = std::chrono::steady_clock::now();
  auto r = c.Post(("/api/v1/studies/" + std::to_string(study) + "/cancel").c_str(), "", "application/json");
  ASSERT_TRUE(r);
  ASSERT_TRUE(wait_until([&] {
    return get_json(c, "/api/v1/cases/" + std::to_string(case_id))["state"] == "cancelled";
  }, 60));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(slurm_state_of(job_id), "CANCELLED");
  const auto k = stored_case(dir, case_id);
  EXPECT_LT(k.sim_time, k.end_time);
  EXPECT_NE(k.job_reason.value_or("").find("by wecopt"), std::string::npos) << *k.job_reason;
  // sim itself saw the SIGTERM, checkpointed and stopped (exit 130), rather
  // than being killed after KillWait.
  const auto case_dir = dir.path() / "data" / "cases" / std::to_string(case_id);
  ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(case_dir / "exit_status"); }, 15));
  EXPECT_EQ(read_text(case_dir / "exit_status"), "130\n");
  EXPECT_TRUE(std::filesystem::exists(case_dir / "checkpoint.bin"));
  std::cout << "[ measured ] cancel to case cancelled (scancel, squeue says CANCELLED): " << seconds
            << " s, at t = " << k.sim_time << " of " << k.end_time << " s\n";
}

TEST_F(SlurmExecutorTest, ACaseThatFailsOnTheNodeCarriesTheErrorToTheCase) {
  TempDir dir;
  RunningService service(dir.path(), 1, use_slurm);
  auto c = service.client();
  // A valid case that cannot run: c0 = 0.05 m/s is far too slow for 0.1 m
  // of water, so sim stops it as unstable (exit 1) within a few steps.
  auto unstable = tiny_case(0.5, "too slow c0");
  unstable["numerics"] = {{"c0", 0.05}};
  const std::int64_t study = submit(c, study_of("fails", {unstable}));
  ASSERT_GT(study, 0);
  ASSERT_TRUE(wait_until([&] { return study_finished(c, study); }, 60));
  const auto s = get_json(c, "/api/v1/studies/" + std::to_string(study));
  const auto k = s["cases"][0];
  EXPECT_EQ(k["state"], "failed") << k.dump(2);
  EXPECT_EQ(k["attempts"], 1) << "an unstable run is not retried";
  const std::string error = k["error"].is_string() ? k["error"].get<std::string>() : "";
  EXPECT_NE(error.find("Slurm job " + k["job"]["id"].get<std::string>() + " FAILED"), std::string::npos)
      << error;
  EXPECT_NE(error.find("wecopt sim exit 1"), std::string::npos) << error;
  EXPECT_NE(error.find("density"), std::string::npos) << "sim's own words: " << error;
  EXPECT_EQ(k["job"]["state"], "FAILED");
  std::cout << "[ measured ] error on the case: " << error << "\n";
}

TEST_F(SlurmExecutorTest, ARestartedServerFollowsTheJobsItSubmitted) {
  TempDir dir;
  std::int64_t study = 0;
  {
    RunningService service(dir.path(), 1, use_slurm);
    auto c = service.client();
    study = submit(c, study_of("outlives", {tiny_case(0.6, "outlives")}));
    ASSERT_GT(study, 0);
    ASSERT_TRUE(wait_until([&] {
      const auto s = get_json(c, "/api/v1/studies/" + std::to_string(study));
      return s.is_object() && !s["cases"].empty() && s["cases"][0].contains("job");
    }, 30));
    service.stop();  // the job runs on without a server
  }
  RunningService service(dir.path(), 1, use_slurm);
  auto c = service.client();
  ASSERT_TRUE(wait_until([&] { return study_finished(c, study); }, 90));
  const auto k = get_json(c, "/api/v1/studies/" + std::to_string(study))["cases"][0];
  EXPECT_EQ(k["state"], "succeeded") << k.dump(2);
  EXPECT_EQ(k["attempts"], 1) << "the job was followed, not run again";
  EXPECT_FALSE(k["results"].empty());
}

}  // namespace wecopt::server
