#pragma once
// The `slurm` executor: each queued case becomes one Slurm batch job that
// runs `wecopt sim` in the case's folder under the data directory, which
// the server and the compute nodes share. One thread of the server claims
// cases and submits them (at most max_jobs at once), follows the jobs with
// squeue (and sacct where accounting is on), writes Slurm's state and
// reason to each case, reads the progress file sim keeps, and records the
// outcome through run_outcome.hpp when a job ends, as the local pool does.
// The server never runs on a compute node. Jobs outlive the server: a
// restarted server watches them again (their ids are in the store).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "wecopt/db/records.hpp"
#include "wecopt/server/executor.hpp"
#include "wecopt/server/executor_options.hpp"

namespace wecopt::db {
class Store;
}

namespace wecopt::server {

namespace slurm {
struct JobVerdict;
}

class SlurmExecutor : public Executor {
 public:
  // Throws std::invalid_argument when the wecopt binary for the nodes is
  // not known (settings.wecopt_binary empty and this program not wecopt).
  SlurmExecutor(db::Store& store, SlurmSettings settings, std::filesystem::path data_dir,
                double checkpoint_interval, int max_attempts);
  ~SlurmExecutor() override;
  SlurmExecutor(const SlurmExecutor&) = delete;
  SlurmExecutor& operator=(const SlurmExecutor&) = delete;

  void start() override;
  void wake() override;
  // scancel on the cases' jobs; they end as cancelled when Slurm says so.
  void cancel(const std::vector<std::int64_t>& case_ids) override;
  // Stops watching. Submitted jobs run on; the next start follows them.
  void shutdown() override;

  const char* name() const override { return "slurm"; }
  int capacity() const override { return settings_.max_jobs; }
  int threads_per_case() const override { return settings_.cpus_per_case; }
  int running() const override;

 private:
  struct Job {
    std::string id;
    std::string state, reason;  // as last written to the store
    double progress_time = -1;
    bool cancel_requested = false;
  };
  void loop();
  void submit_queued();
  bool submit(const db::CaseRecord& c);
  void follow_jobs();
  // Stores a job's end; true when it ended (the job is then forgotten).
  bool conclude(std::int64_t case_id, const Job& job, const slurm::JobVerdict& verdict);

  db::Store& store_;
  SlurmSettings settings_;
  std::filesystem::path data_dir_;
  double checkpoint_interval_;
  int max_attempts_;
  mutable std::mutex mutex_;
  std::condition_variable wake_cv_;
  bool woken_ = false, stopping_ = false;
  std::map<std::int64_t, Job> jobs_;        // by case id; only the loop thread adds or removes
  std::set<std::int64_t> cancel_requested_;  // cases whose job is not yet submitted
  int submit_failures_ = 0;                  // in a row: backs off submission
  std::thread thread_;
};

}  // namespace wecopt::server
