#pragma once
// Which executor runs a server's cases, and the settings of the slurm one:
// read from `wecopt serve` and `wecopt run` command lines alike.
#include <memory>
#include <string>
#include <vector>

namespace wecopt::db {
class Store;
}

namespace wecopt::server {

class Executor;
struct PoolOptions;

struct SlurmSettings {
  std::string partition;        // sbatch --partition; empty: the cluster's default
  std::string account;          // sbatch --account; empty: the user's default
  std::string time_limit;       // sbatch --time, e.g. "02:00:00"; empty: the partition's
  int cpus_per_case = 1;        // sbatch --cpus-per-task, and the solver's threads
  std::vector<std::string> extra_options;  // more sbatch options, e.g. "--qos=short"
  // `wecopt` as the compute nodes find it (an absolute path on the shared
  // file system); empty: this program, when it is wecopt.
  std::string wecopt_binary;
  int max_jobs = 100;           // cases submitted (pending or running) at once
  double poll_interval = 5;     // seconds between squeue calls
};

struct ExecutorSettings {
  std::string kind = "local";   // "local" or "slurm"
  SlurmSettings slurm;
};

// Reads one `--executor` or `--slurm-*` option into `s`; returns false when
// `option` is neither. Throws UsageError naming the option and its allowed
// values.
bool read_executor_option(const std::string& option, const std::string& value, ExecutorSettings& s);
// The help lines of those options.
const char* executor_usage();

// The executor `s` names. `local` is sized by `pool`; both take its data
// folder, checkpoint interval and retry budget. Throws
// std::invalid_argument for settings that cannot work (see SlurmExecutor).
std::unique_ptr<Executor> make_executor(db::Store& store, const ExecutorSettings& s,
                                        const PoolOptions& pool);

}  // namespace wecopt::server
