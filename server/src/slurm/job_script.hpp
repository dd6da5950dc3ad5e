#pragma once
// The batch job of one case: the sbatch options and the script that runs
// `wecopt sim` in the case's folder on the shared file system. The script
// forwards SIGTERM (scancel, the time limit, preemption) to sim, which
// checkpoints and stops, and writes sim's exit status to the folder, so
// the server learns how sim ended even after Slurm has forgotten the job.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "wecopt/server/executor_options.hpp"

namespace wecopt::server::slurm {

// The files of a case folder the job writes beside sim's results.
inline constexpr const char* case_file = "case.json";
inline constexpr const char* script_file = "job.sh";
inline constexpr const char* log_file = "slurm.log";
inline constexpr const char* exit_status_file = "exit_status";
inline constexpr const char* progress_file = "progress.json";

std::vector<std::string> sbatch_options(std::int64_t case_id, const std::filesystem::path& case_dir,
                                        const SlurmSettings& settings);

std::string job_script(const std::filesystem::path& case_dir, const std::string& wecopt_binary,
                       int threads, double checkpoint_interval);

// `text` in single quotes, for a POSIX shell.
std::string shell_quoted(const std::string& text);

}  // namespace wecopt::server::slurm
