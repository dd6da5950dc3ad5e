#include "fixed_points_strategy.hpp"

#include "design_space.hpp"

namespace wecopt::opt {

std::vector<std::vector<double>> full_factorial(const StudySpec& spec) {
  std::vector<std::vector<double>> levels;
  for (const auto& v : spec.variables) levels.push_back(v.grid_levels());
  const DesignSpace space(spec);
  std::vector<std::vector<double>> out;
  std::vector<std::size_t> index(levels.size(), 0);
  while (true) {
    std::vector<double> x(levels.size());
    for (std::size_t i = 0; i < levels.size(); ++i) x[i] = levels[i][index[i]];
    if (space.feasible(x)) out.push_back(std::move(x));
    std::size_t i = levels.size();
    while (i > 0 && ++index[i - 1] == levels[i - 1].size()) index[--i] = 0;
    if (i == 0) break;
  }
  return out;
}

FixedPointsStrategy::FixedPointsStrategy(Ledger& ledger, std::vector<std::vector<double>> designs, int fidelity)
    : ledger_(ledger), designs_(std::move(designs)), fidelity_(fidelity) {}

std::vector<Point> FixedPointsStrategy::ask(std::size_t max_points) {
  std::vector<Point> out;
  while (!exhausted() && out.size() < max_points) out.push_back(ledger_.issue(designs_[next_++], fidelity_));
  return out;
}

}  // namespace wecopt::opt
