#include "scheduler.hpp"

#include <sstream>

#include "command.hpp"

namespace wecopt::server::slurm {
namespace {

std::string joined(const std::vector<std::string>& ids) {
  std::string s;
  for (const auto& id : ids) s += (s.empty() ? "" : ",") + id;
  return s;
}

std::string first_line(const std::string& text) {
  const auto end = text.find('\n');
  return text.substr(0, end);
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

// Lines of "id|state|reason".
void read_state_lines(const std::string& text, std::map<std::string, JobStatus>& into) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const auto a = line.find('|');
    if (a == std::string::npos) continue;
    const auto b = line.find('|', a + 1);
    JobStatus s;
    s.state = line.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
    // sacct writes "CANCELLED by 1000": the state is the first word.
    s.state = s.state.substr(0, s.state.find(' '));
    if (b != std::string::npos) s.reason = trimmed(line.substr(b + 1));
    into[line.substr(0, a)] = s;
  }
}

}  // namespace

std::string submit_batch_job(const std::vector<std::string>& sbatch_options,
                             const std::filesystem::path& script) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), sbatch_options.begin(), sbatch_options.end());
  argv.push_back(script.string());
  const CommandResult r = run_command(argv);
  if (r.exit_code != 0)
    throw SchedulerError("sbatch failed (exit " + std::to_string(r.exit_code) +
                         "): " + trimmed(r.err.empty() ? r.out : r.err));
  // --parsable prints "jobid" or "jobid;cluster".
  std::string id = first_line(trimmed(r.out));
  id = id.substr(0, id.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789_") != std::string::npos)
    throw SchedulerError("sbatch printed no job id: '" + trimmed(r.out) + "'");
  return id;
}

std::map<std::string, JobStatus> job_states(const std::vector<std::string>& job_ids) {
  std::map<std::string, JobStatus> found;
  if (job_ids.empty()) return found;
  const CommandResult q =
      run_command({"squeue", "--noheader", "--states=all", "--jobs=" + joined(job_ids),
                   "--format=%i|%T|%r"});
  // squeue fails when it knows none of the ids; that is an answer, not an outage.
  if (q.exit_code != 0 && q.err.find("Invalid job id") == std::string::npos)
    throw SchedulerError("squeue failed (exit " + std::to_string(q.exit_code) +
                         "): " + trimmed(q.err));
  read_state_lines(q.out, found);
  std::vector<std::string> missing;
  for (const auto& id : job_ids)
    if (!found.count(id)) missing.push_back(id);
  if (missing.empty()) return found;
  // Without accounting storage sacct fails; the caller then has only what
  // the job left in its case folder.
  const CommandResult a =
      run_command({"sacct", "--noheader", "--parsable2", "--allocations", "--jobs=" + joined(missing),
                   "--format=JobIDRaw,State,Reason"});
  if (a.exit_code == 0) {
    std::map<std::string, JobStatus> accounted;
    read_state_lines(a.out, accounted);
    for (const auto& id : missing)
      if (auto it = accounted.find(id); it != accounted.end()) found[id] = it->second;
  }
  return found;
}

void cancel_jobs(const std::vector<std::string>& job_ids) {
  if (job_ids.empty()) return;
  std::vector<std::string> argv = {"scancel"};
  argv.insert(argv.end(), job_ids.begin(), job_ids.end());
  const CommandResult r = run_command(argv);
  if (r.exit_code != 0 && r.err.find("already completing or completed") == std::string::npos &&
      r.err.find("Invalid job id") == std::string::npos)
    throw SchedulerError("scancel failed (exit " + std::to_string(r.exit_code) +
                         "): " + trimmed(r.err));
}

}  // namespace wecopt::server::slurm
