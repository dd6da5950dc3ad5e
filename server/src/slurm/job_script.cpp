#include "job_script.hpp"

#include <sstream>

namespace wecopt::server::slurm {

std::string shell_quoted(const std::string& text) {
  std::string q = "'";
  for (char ch : text) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::vector<std::string> sbatch_options(std::int64_t case_id, const std::filesystem::path& case_dir,
                                        const SlurmSettings& settings) {
  std::vector<std::string> o = {
      "--job-name=wecopt-case-" + std::to_string(case_id),
      "--chdir=" + case_dir.string(),
      "--output=" + (case_dir / log_file).string(),
      // A requeued job appends to the log of its earlier runs.
      "--open-mode=append",
      // Preemption and node failures put the job back in Slurm's queue; its
      // next run resumes from the checkpoint.
      "--requeue",
      "--nodes=1",
      "--ntasks=1",
      "--cpus-per-task=" + std::to_string(settings.cpus_per_case),
  };
  if (!settings.partition.empty()) o.push_back("--partition=" + settings.partition);
  if (!settings.account.empty()) o.push_back("--account=" + settings.account);
  if (!settings.time_limit.empty()) o.push_back("--time=" + settings.time_limit);
  o.insert(o.end(), settings.extra_options.begin(), settings.extra_options.end());
  return o;
}

std::string job_script(const std::filesystem::path& case_dir, const std::string& wecopt_binary,
                       int threads, double checkpoint_interval) {
  const std::string dir = shell_quoted(case_dir.string());
  std::ostringstream s;
  s.precision(17);
  s << "#!/bin/bash\n"
    << "# One wecopt case as a Slurm batch job, written by the slurm executor.\n"
    << "cd " << dir << " || exit 3\n"
    << "rm -f " << exit_status_file << "\n"
    << "echo \"wecopt: job ${SLURM_JOB_ID:-?} on $(hostname), run ${SLURM_RESTART_COUNT:-0}, "
       "$(date -u +%FT%TZ)\"\n"
    << shell_quoted(wecopt_binary) << " sim " << case_file << " --out . --threads " << threads
    << " --checkpoint " << checkpoint_interval << " --progress-file " << progress_file << " &\n"
    << "sim=$!\n"
    << "trap 'kill -TERM $sim 2>/dev/null' TERM INT\n"
    << "wait $sim; status=$?\n"
    // A trapped signal ends the first wait early; sim is still finishing.
    << "while kill -0 $sim 2>/dev/null; do wait $sim; status=$?; done\n"
    << "echo $status > " << exit_status_file << ".tmp && mv " << exit_status_file << ".tmp "
    << exit_status_file << "\n"
    << "exit $status\n";
  return s.str();
}

}  // namespace wecopt::server::slurm
