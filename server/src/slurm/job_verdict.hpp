#pragma once
// What a Slurm job's state means for the case it runs. Slurm's states
// (PENDING, RUNNING, COMPLETED, FAILED, CANCELLED, TIMEOUT, OUT_OF_MEMORY,
// NODE_FAIL, PREEMPTED, ...) map onto wecopt's few case states, and the
// exit status the job script left in the case folder says why `wecopt
// sim` failed (1 unstable, 2 invalid case, 3 may pass, 130 interrupted).
#include <optional>
#include <string>

#include "scheduler.hpp"
#include "wecopt/server/run_outcome.hpp"

namespace wecopt::server::slurm {

enum class JobFate {
  waiting,    // queued in Slurm, or requeued there: the case stays running
  running,    // on a node: follow its progress file
  succeeded,  // ingest summary.json and the artifacts
  failed,     // record `failure` with `message`
  cancelled,  // scancel, by wecopt or by someone else
  requeue,    // back to wecopt's queue, the attempt not counted (preempted)
};

struct JobVerdict {
  JobFate fate = JobFate::waiting;
  RunFailure failure = RunFailure::transient;
  std::string message;  // for failed (the error) and cancelled (who did it)
};

// `exit_status` is what the job script wrote when `wecopt sim` ended (none
// when the job was killed first); `log_tail` the last lines of its output;
// `cancel_requested` whether wecopt asked for the cancel.
JobVerdict judge_job(const std::string& job_id, const JobStatus& status,
                     std::optional<int> exit_status, const std::string& log_tail,
                     bool cancel_requested);

// A job Slurm no longer knows (squeue forgot it, sacct has no record):
// judged by its exit status alone, or lost when it left none.
JobVerdict judge_forgotten_job(const std::string& job_id, std::optional<int> exit_status,
                               const std::string& log_tail, bool cancel_requested);

}  // namespace wecopt::server::slurm
