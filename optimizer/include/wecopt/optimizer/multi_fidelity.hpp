#pragma once
// Multi-fidelity screening: a study runs its method at the coarsest dx,
// then re-runs its best few designs at every finer dx. The report says how
// much each figure moved and whether the ranking held.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "wecopt/optimizer/convergence_index.hpp"
#include "wecopt/optimizer/evaluation.hpp"

namespace wecopt::opt {

struct RerunDesign {
  std::vector<double> x;
  std::vector<std::optional<Evaluation>> by_fidelity;  // coarse to fine; empty slot: not told or failed
  std::vector<int> rank_by_fidelity;   // 1 = best at that fidelity among the re-run designs; 0: no value
  double objective_change = 0;         // finest minus coarsest objective
  std::map<std::string, GridConvergence> gci;  // per figure, with three fidelities
};

struct FidelityReport {
  std::vector<double> dx_fractions;
  std::vector<RerunDesign> designs;    // in coarse ranking order, best first
  bool ranking_held = false;           // the finest fidelity orders the designs as the coarsest did
};

}  // namespace wecopt::opt
