#include "wecopt/server/executor_options.hpp"

#include <cstdlib>

#include "wecopt/server/options.hpp"
#include "wecopt/server/slurm_executor.hpp"
#include "wecopt/server/worker_pool.hpp"

namespace wecopt::server {
namespace {

// sbatch takes [days-]hours:minutes:seconds and shorter forms; the digits
// and separators are checked here, Slurm checks the rest at submission.
bool looks_like_time_limit(const std::string& v) {
  if (v == "UNLIMITED" || v == "INFINITE") return true;
  if (v.empty()) return false;
  for (char ch : v)
    if (!(ch >= '0' && ch <= '9') && ch != ':' && ch != '-') return false;
  return v.front() != ':' && v.back() != ':' && v.front() != '-';
}

long bounded_integer(const std::string& option, const std::string& value, long lo, long hi) {
  char* end = nullptr;
  const long v = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || v < lo || v > hi)
    throw UsageError(option + " must be an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + value + "'");
  return v;
}

}  // namespace

bool read_executor_option(const std::string& option, const std::string& value, ExecutorSettings& s) {
  SlurmSettings& slurm = s.slurm;
  if (option == "--executor") {
    if (value != "local" && value != "slurm")
      throw UsageError("--executor must be local or slurm, got '" + value + "'");
    s.kind = value;
  } else if (option == "--slurm-partition") {
    slurm.partition = value;
  } else if (option == "--slurm-account") {
    slurm.account = value;
  } else if (option == "--slurm-time") {
    if (!looks_like_time_limit(value))
      throw UsageError("--slurm-time must be a Slurm time limit ([days-]hours:minutes:seconds, "
                       "minutes, or UNLIMITED), got '" + value + "'");
    slurm.time_limit = value;
  } else if (option == "--slurm-cpus-per-case") {
    slurm.cpus_per_case = static_cast<int>(bounded_integer(option, value, 1, 1024));
  } else if (option == "--slurm-option") {
    if (value.rfind("-", 0) != 0)
      throw UsageError("--slurm-option takes one sbatch option such as --qos=short, got '" +
                       value + "'");
    slurm.extra_options.push_back(value);
  } else if (option == "--slurm-wecopt") {
    if (value.empty() || value.front() != '/')
      throw UsageError("--slurm-wecopt must be an absolute path (as the compute nodes see it), got '" +
                       value + "'");
    slurm.wecopt_binary = value;
  } else if (option == "--slurm-max-jobs") {
    slurm.max_jobs = static_cast<int>(bounded_integer(option, value, 1, 100000));
  } else if (option == "--slurm-poll-interval") {
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !(v >= 0.1 && v <= 3600))
      throw UsageError("--slurm-poll-interval must be a number of seconds in [0.1, 3600], got '" +
                       value + "'");
    slurm.poll_interval = v;
  } else {
    return false;
  }
  return true;
}

const char* executor_usage() {
  return R"(  --executor E           local (default: this machine's cores) or slurm
                         (one batch job per case; docs/cluster.md)
  --slurm-partition P    sbatch --partition (default: the cluster's)
  --slurm-account A      sbatch --account (default: yours)
  --slurm-time T         sbatch --time of each case, e.g. 02:00:00
  --slurm-cpus-per-case N  sbatch --cpus-per-task, the solver's threads (default 1)
  --slurm-option OPT     one more sbatch option, e.g. --qos=short (repeatable)
  --slurm-wecopt PATH    wecopt on the compute nodes (default: this program)
  --slurm-max-jobs N     cases submitted at once (default 100)
  --slurm-poll-interval S  seconds between squeue calls (default 5)
)";
}

std::unique_ptr<Executor> make_executor(db::Store& store, const ExecutorSettings& s,
                                        const PoolOptions& pool) {
  if (s.kind == "slurm")
    return std::make_unique<SlurmExecutor>(store, s.slurm, pool.data_dir, pool.checkpoint_interval,
                                           pool.max_attempts);
  return std::make_unique<WorkerPool>(store, pool);
}

}  // namespace wecopt::server
