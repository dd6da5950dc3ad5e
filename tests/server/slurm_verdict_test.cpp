// How the slurm executor reads Slurm's job states and sim's exit statuses,
// and the job script it writes; no Slurm needed.
#include <gtest/gtest.h>

#include <algorithm>

#include "slurm/job_script.hpp"
#include "slurm/job_verdict.hpp"

namespace wecopt::server::slurm {

namespace {

JobVerdict judge(const std::string& state, std::optional<int> exit_status = std::nullopt,
                 bool by_wecopt = false) {
  return judge_job("42", {state, "None"}, exit_status, "what sim said", by_wecopt);
}

}  // namespace

TEST(SlurmVerdict, WaitingAndRunningStatesLeaveTheCaseRunning) {
  for (const char* s : {"PENDING", "CONFIGURING", "REQUEUED", "SUSPENDED"})
    EXPECT_EQ(judge(s).fate, JobFate::waiting) << s;
  for (const char* s : {"RUNNING", "COMPLETING"}) EXPECT_EQ(judge(s).fate, JobFate::running) << s;
}

TEST(SlurmVerdict, SimsExitStatusDecidesSuccessAndWhetherToRetry) {
  EXPECT_EQ(judge("COMPLETED", 0).fate, JobFate::succeeded);
  const auto unstable = judge("FAILED", 1);
  EXPECT_EQ(unstable.fate, JobFate::failed);
  EXPECT_EQ(unstable.failure, RunFailure::permanent);
  EXPECT_EQ(unstable.message, "Slurm job 42 FAILED, wecopt sim exit 1: what sim said");
  EXPECT_EQ(judge("FAILED", 2).failure, RunFailure::invalid_case);
  EXPECT_EQ(judge("FAILED", 3).failure, RunFailure::transient);
  EXPECT_EQ(judge("FAILED", 127).failure, RunFailure::transient);  // no wecopt on the node
  EXPECT_EQ(judge("FAILED", 130).fate, JobFate::requeue);
}

TEST(SlurmVerdict, SchedulerEndsMapOntoCaseStatesWithTheirReason) {
  const auto timeout = judge("TIMEOUT");
  EXPECT_EQ(timeout.fate, JobFate::failed);
  EXPECT_EQ(timeout.failure, RunFailure::transient);
  EXPECT_NE(timeout.message.find("time limit"), std::string::npos);
  EXPECT_EQ(judge("OUT_OF_MEMORY").failure, RunFailure::permanent);
  EXPECT_EQ(judge("NODE_FAIL").failure, RunFailure::transient);
  EXPECT_EQ(judge("PREEMPTED").fate, JobFate::requeue);
  const auto by_us = judge("CANCELLED", std::nullopt, true);
  EXPECT_EQ(by_us.fate, JobFate::cancelled);
  EXPECT_NE(by_us.message.find("by wecopt"), std::string::npos);
  EXPECT_NE(judge("CANCELLED").message.find("outside wecopt"), std::string::npos);
}

TEST(SlurmVerdict, AForgottenJobIsJudgedByTheStatusItLeftOrLost) {
  EXPECT_EQ(judge_forgotten_job("7", 0, "", false).fate, JobFate::succeeded);
  EXPECT_EQ(judge_forgotten_job("7", 2, "bad", false).failure, RunFailure::invalid_case);
  const auto lost = judge_forgotten_job("7", std::nullopt, "", false);
  EXPECT_EQ(lost.fate, JobFate::failed);
  EXPECT_EQ(lost.failure, RunFailure::transient);
  EXPECT_EQ(judge_forgotten_job("7", 130, "", true).fate, JobFate::cancelled);
}

TEST(SlurmJobScript, RunsTheGivenWecoptInTheCaseFolderAndKeepsItsExitStatus) {
  const std::string s = job_script("/shared/data/cases/5", "/opt/wecopt it's/bin/wecopt", 4, 60);
  EXPECT_NE(s.find("cd '/shared/data/cases/5' || exit 3"), std::string::npos) << s;
  EXPECT_NE(s.find("'/opt/wecopt it'\\''s/bin/wecopt' sim case.json --out . --threads 4 "
                   "--checkpoint 60 --progress-file progress.json &"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("trap 'kill -TERM $sim 2>/dev/null' TERM INT"), std::string::npos);
  EXPECT_NE(s.find("mv exit_status.tmp exit_status"), std::string::npos);
}

TEST(SlurmJobScript, SbatchOptionsCarryTheServersSettings) {
  SlurmSettings st;
  st.partition = "short";
  st.account = "wave";
  st.time_limit = "01:00:00";
  st.cpus_per_case = 8;
  st.extra_options = {"--qos=low", "--mem=4G"};
  const auto o = sbatch_options(5, "/d/cases/5", st);
  for (const char* want : {"--job-name=wecopt-case-5", "--output=/d/cases/5/slurm.log", "--requeue",
                           "--cpus-per-task=8", "--partition=short", "--account=wave",
                           "--time=01:00:00", "--qos=low", "--mem=4G"})
    EXPECT_NE(std::find(o.begin(), o.end(), want), o.end()) << want;
  const auto plain = sbatch_options(5, "/d/cases/5", SlurmSettings{});
  for (const auto& opt : plain) EXPECT_EQ(opt.rfind("--partition", 0), std::string::npos);
}

}  // namespace wecopt::server::slurm
