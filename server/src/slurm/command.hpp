#pragma once
// Runs a program with arguments (no shell) and collects what it printed:
// how the slurm executor talks to sbatch, squeue, sacct and scancel.
#include <string>
#include <vector>

namespace wecopt::server::slurm {

struct CommandResult {
  int exit_code = 0;  // 127: the program was not found
  std::string out, err;
};

CommandResult run_command(const std::vector<std::string>& argv);

}  // namespace wecopt::server::slurm
