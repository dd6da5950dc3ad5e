#include "wecopt/optimizer/results.hpp"

#include <cmath>
#include <limits>

namespace wecopt::opt {

std::vector<ConvergencePoint> convergence_history(const History& history, int fidelity) {
  std::vector<ConvergencePoint> out;
  for (const auto& e : history)
    if (e.fidelity == fidelity) out.push_back({out.size() + 1, e.objective, e.best_so_far});
  return out;
}

std::vector<MainEffect> main_effects(const StudySpec& spec, const History& history, int fidelity) {
  std::vector<MainEffect> out;
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    const auto& v = spec.variables[i];
    MainEffect m{v.name, v.grid_levels(), {}, {}};
    std::vector<double> sum(m.levels.size(), 0.0);
    m.count.assign(m.levels.size(), 0);
    const double tol = 1e-9 * std::max(1.0, std::abs(v.max - v.min));
    for (const auto& e : history) {
      if (e.failed || e.fidelity != fidelity) continue;
      for (std::size_t l = 0; l < m.levels.size(); ++l)
        if (std::abs(e.x[i] - m.levels[l]) <= tol) sum[l] += e.objective, ++m.count[l];
    }
    for (std::size_t l = 0; l < m.levels.size(); ++l)
      m.mean_objective.push_back(m.count[l] ? sum[l] / double(m.count[l]) : std::numeric_limits<double>::quiet_NaN());
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace wecopt::opt
