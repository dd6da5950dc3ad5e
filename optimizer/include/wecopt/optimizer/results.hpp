#pragma once
// What a study's results show besides every evaluation: the convergence
// history and, for grids, the main effect of each variable.
#include <string>
#include <vector>

#include "wecopt/optimizer/evaluation.hpp"
#include "wecopt/optimizer/study_spec.hpp"

namespace wecopt::opt {

struct ConvergencePoint {
  std::size_t evaluation = 0;  // 1, 2, ... in the order told
  double objective = 0;        // NaN for a failed evaluation
  double best_so_far = 0;      // NaN until the first success
};

// The objective per evaluation and the best so far, at one fidelity.
std::vector<ConvergencePoint> convergence_history(const History& history, int fidelity = 0);

// Main effect of a variable: the mean objective over the successful
// evaluations at each of its levels (the other variables averaged over).
struct MainEffect {
  std::string variable;
  std::vector<double> levels;
  std::vector<double> mean_objective;  // NaN where no evaluation succeeded
  std::vector<std::size_t> count;
};

// One entry per variable, from the evaluations at `fidelity`; the levels
// are each variable's grid levels.
std::vector<MainEffect> main_effects(const StudySpec& spec, const History& history, int fidelity = 0);

}  // namespace wecopt::opt
