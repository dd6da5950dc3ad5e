#pragma once
// Slurm's command-line tools, as the slurm executor uses them: submit a
// batch job, ask for the state of some jobs, cancel jobs.
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace wecopt::server::slurm {

// A Slurm command failed in a way that says nothing of any one job: the
// controller is unreachable, or the tools are missing.
class SchedulerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct JobStatus {
  std::string state;   // PENDING, RUNNING, COMPLETED, FAILED, CANCELLED, TIMEOUT, ...
  std::string reason;  // Priority, Resources, NonZeroExitCode, None, ...
};

// `sbatch --parsable OPTIONS SCRIPT`; returns the job id. Throws
// SchedulerError with sbatch's own message.
std::string submit_batch_job(const std::vector<std::string>& sbatch_options,
                             const std::filesystem::path& script);

// The jobs Slurm still knows, by id: squeue (which shows finished jobs for
// MinJobAge after they end), then sacct for the rest where accounting is
// on. A job neither knows is missing from the answer.
std::map<std::string, JobStatus> job_states(const std::vector<std::string>& job_ids);

// scancel; a job that already ended is no error.
void cancel_jobs(const std::vector<std::string>& job_ids);

}  // namespace wecopt::server::slurm
