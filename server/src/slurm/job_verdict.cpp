#include "job_verdict.hpp"

#include <set>

namespace wecopt::server::slurm {
namespace {

const std::set<std::string> waiting_states = {
    "PENDING",   "CONFIGURING", "REQUEUED",  "REQUEUE_FED", "REQUEUE_HOLD",
    "RESV_DEL_HOLD", "SUSPENDED", "STOPPED", "RESIZING",  "SPECIAL_EXIT"};
const std::set<std::string> running_states = {"RUNNING", "COMPLETING", "SIGNALING", "STAGE_OUT"};

std::string describe(const std::string& job_id, const JobStatus& s) {
  std::string d = "Slurm job " + job_id + " " + s.state;
  if (!s.reason.empty() && s.reason != "None") d += " (" + s.reason + ")";
  return d;
}

// What `wecopt sim` said when it ended with `exit_status`.
JobVerdict judge_exit(const std::string& what, int exit_status, const std::string& log_tail) {
  JobVerdict v;
  if (exit_status == 0) {
    v.fate = JobFate::succeeded;
    return v;
  }
  v.fate = JobFate::failed;
  const std::string said = log_tail.empty() ? "" : ": " + log_tail;
  switch (exit_status) {
    case 1: v.failure = RunFailure::permanent; break;     // unstable run
    case 2: v.failure = RunFailure::invalid_case; break;  // bad case
    case 130:  // stopped by a signal that was not a cancel: run again from the checkpoint
      v.fate = JobFate::requeue;
      break;
    default: v.failure = RunFailure::transient; break;  // 3: may pass; 127: no wecopt there
  }
  v.message = what + ", wecopt sim exit " + std::to_string(exit_status) + said;
  return v;
}

}  // namespace

JobVerdict judge_job(const std::string& job_id, const JobStatus& status,
                     std::optional<int> exit_status, const std::string& log_tail,
                     bool cancel_requested) {
  const std::string& s = status.state;
  const std::string what = describe(job_id, status);
  JobVerdict v;
  if (waiting_states.count(s)) return v;
  if (running_states.count(s)) {
    v.fate = JobFate::running;
    return v;
  }
  if (s == "CANCELLED") {
    v.fate = JobFate::cancelled;
    v.message = cancel_requested ? what + " by wecopt" : what + " outside wecopt (scancel)";
    return v;
  }
  if (s == "COMPLETED" || s == "FAILED") {
    // The script's own record is the better word on how sim ended; with none,
    // the job died before sim could say (the script could not start it).
    if (exit_status) return judge_exit(what, *exit_status, log_tail);
    v.fate = s == "COMPLETED" ? JobFate::succeeded : JobFate::failed;
    v.message = what + ", and its script left no exit status" +
                (log_tail.empty() ? "" : ": " + log_tail);
    return v;
  }
  v.fate = JobFate::failed;
  if (s == "TIMEOUT") {
    // sim checkpointed on the SIGTERM that came before the kill: the next
    // attempt continues from there.
    v.message = what + ": the case hit the time limit (--slurm-time); the next attempt resumes "
                       "from its checkpoint";
  } else if (s == "OUT_OF_MEMORY") {
    v.failure = RunFailure::permanent;
    v.message = what + ": the case needs more memory than the job asked for (add "
                       "--slurm-option=--mem=...)";
  } else if (s == "NODE_FAIL" || s == "BOOT_FAIL") {
    v.message = what + ": the node failed; the next attempt resumes from the checkpoint";
  } else if (s == "PREEMPTED") {
    v.fate = JobFate::requeue;
    v.message = what;
  } else if (s == "DEADLINE") {
    v.failure = RunFailure::permanent;
    v.message = what + ": the job's deadline passed before it could run";
  } else {
    v.message = what + ": not a state wecopt knows; retried while attempts remain";
  }
  return v;
}

JobVerdict judge_forgotten_job(const std::string& job_id, std::optional<int> exit_status,
                               const std::string& log_tail, bool cancel_requested) {
  const std::string what = "Slurm job " + job_id + " (no longer known to squeue or sacct)";
  if (exit_status) {
    if (cancel_requested && *exit_status == 130) return {JobFate::cancelled, {}, what + " by wecopt"};
    return judge_exit(what, *exit_status, log_tail);
  }
  if (cancel_requested) return {JobFate::cancelled, {}, what + " by wecopt"};
  return {JobFate::failed, RunFailure::transient,
          what + " left no exit status: it was lost (a node or controller restart?)" +
              (log_tail.empty() ? "" : "; its log ends: " + log_tail)};
}

}  // namespace wecopt::server::slurm
