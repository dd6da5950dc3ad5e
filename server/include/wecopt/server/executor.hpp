#pragma once
// How queued cases get run. An executor claims queued cases from the
// store, has each one run somewhere, watches it, and records its outcome
// through the functions of run_outcome.hpp, so that every executor stores
// results, artifacts, failures and cancels the same way. Two exist:
// `local` (the worker pool: threads of this process) and `slurm` (one
// batch job per case on a cluster, running `wecopt sim`).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace wecopt::server {

class Executor {
 public:
  virtual ~Executor() = default;

  virtual void start() = 0;
  // New work was queued: look for it now rather than at the next poll.
  virtual void wake() = 0;
  // Stops these cases' runs (a user's cancel); they end as cancelled.
  virtual void cancel(const std::vector<std::int64_t>& case_ids) = 0;
  // Stops taking work and waits for the executor's threads. Local runs
  // checkpoint and go back to the queue; cluster jobs run on, and the next
  // start watches them again.
  virtual void shutdown() = 0;

  virtual const char* name() const = 0;   // "local" or "slurm"
  virtual int capacity() const = 0;        // cases it runs (or submits) at once
  virtual int threads_per_case() const = 0;
  virtual int running() const = 0;
};

}  // namespace wecopt::server
