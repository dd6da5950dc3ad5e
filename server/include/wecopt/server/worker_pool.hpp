#pragma once
// The `local` executor, workers that run queued cases in this process:
// each claims a case from the store,
// runs the solver on it in its own folder under the data directory, and
// records progress, outcome, results and artifacts. Cancel and shutdown
// both stop a run through the solver's cancel flag; a run stopped by
// shutdown goes back to the queue and resumes from its checkpoint.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "wecopt/db/records.hpp"
#include "wecopt/server/executor.hpp"

namespace wecopt::db {
class Store;
}

namespace wecopt::server {

struct PoolOptions {
  int workers = 1;
  int threads_per_case = 1;
  std::filesystem::path data_dir;
  double checkpoint_interval = 300;  // wall seconds
  int max_attempts = 3;
  double progress_write_interval = 1.0;  // wall seconds between progress writes
};

class WorkerPool : public Executor {
 public:
  WorkerPool(db::Store& store, PoolOptions options);
  ~WorkerPool() override;
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void start() override;
  void wake() override;
  void cancel(const std::vector<std::int64_t>& case_ids) override;
  // Stops taking work, asks every run to checkpoint and stop, waits for the
  // workers. Those runs are queued again.
  void shutdown() override;

  const char* name() const override { return "local"; }
  int capacity() const override { return options_.workers; }
  int threads_per_case() const override { return options_.threads_per_case; }
  int running() const override;
  const PoolOptions& options() const { return options_; }

 private:
  struct Run {
    std::atomic<bool> stop{false};
    std::atomic<bool> by_user{false};
  };
  void work_loop();
  void run(const db::CaseRecord& c);
  void run_and_record(const db::CaseRecord& c, Run& handle);
  std::shared_ptr<Run> register_run(std::int64_t case_id);
  void unregister_run(std::int64_t case_id);

  db::Store& store_;
  PoolOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_cv_;
  std::uint64_t wake_generation_ = 0;
  bool stopping_ = false;
  std::map<std::int64_t, std::shared_ptr<Run>> runs_;
  std::set<std::int64_t> cancel_requested_;  // cancels that came before the run registered
  std::vector<std::thread> threads_;
};

}  // namespace wecopt::server
