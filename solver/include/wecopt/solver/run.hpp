#pragma once
// Runs one case to its end time and writes its results: the interface the
// CLI, the service and the optimiser's evaluator use.
//
//   out_dir/results.h5    gauge and monitor series, particle snapshots
//   out_dir/results.xdmf  the snapshots for ParaView
//   out_dir/summary.json  counts, timings, figures of merit, case hash
//   out_dir/checkpoint.bin  the latest restart point (removed when done)
#include <atomic>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "wecopt/solver/case.hpp"

namespace wecopt {

struct Progress {
  double time = 0, end_time = 0;
  long step = 0;
  double wall_seconds = 0;
  double steps_per_second = 0;
  double eta_seconds = 0;
};

struct RunOptions {
  std::string out_dir;
  int threads = 0;  // 0: OpenMP's default
  std::function<void(const Progress&)> on_progress;  // about twice a second
  std::function<void(const std::string&)> on_warning;  // e.g. the density guard, once each
  double progress_interval = 0.5;                    // wall seconds
  const std::atomic<bool>* cancel = nullptr;         // set: stop within a step
  double checkpoint_interval = 300;                  // wall seconds; <= 0: never
  bool resume = true;  // continue from out_dir/checkpoint.bin when it exists
  long max_steps = -1;  // stop after this many steps (benchmarks); -1: no limit
};

// Throws CaseError (bad case), SimulationError (unstable run) or Cancelled.
// On every exit what was written to out_dir stays a valid file set.
nlohmann::json run_case(const Case& c, const RunOptions& options);

const char* solver_version();

}  // namespace wecopt
