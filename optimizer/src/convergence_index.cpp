#include "wecopt/optimizer/convergence_index.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wecopt::opt {

bool GridConvergence::asymptotic() const {
  if (converged || gci_fine <= 0) return converged;
  const double ratio = gci_medium / (std::pow(r21, observed_order) * gci_fine);
  return std::abs(ratio - 1.0) < 0.1;
}

GridConvergence grid_convergence(double f1, double f2, double f3, double h1, double h2, double h3,
                                 double safety_factor) {
  if (!(h1 > 0 && h1 < h2 && h2 < h3))
    throw std::invalid_argument("grid_convergence: spacings must satisfy 0 < h_fine < h_medium < h_coarse");
  GridConvergence g;
  const double r21 = h2 / h1, r32 = h3 / h2;
  g.r21 = r21;
  const double e21 = f2 - f1, e32 = f3 - f2;
  const double scale = std::max({std::abs(f1), std::abs(f2), std::abs(f3), 1e-300});
  if (std::abs(e21) <= 1e-12 * scale && std::abs(e32) <= 1e-12 * scale) {
    g.converged = true;
    g.extrapolated = f1;
    return g;
  }
  if (f1 == 0) throw std::invalid_argument("grid_convergence: the finest value is 0, the relative GCI is undefined");
  if (std::abs(e21) <= 1e-12 * scale) {
    // The fine pair agrees, the coarse pair does not: convergence faster
    // than any order the three values can resolve.
    g.converged = true;
    g.extrapolated = f1;
    return g;
  }
  const double s = (e32 / e21) >= 0 ? 1.0 : -1.0;
  g.oscillatory = s < 0;
  // Fixed-point iteration of p = |ln|e32/e21| + q(p)| / ln r21,
  // q(p) = ln((r21^p - s) / (r32^p - s)) (Celik et al. 2008, eqs. 3-5).
  double p = std::abs(std::log(std::abs(e32 / e21))) / std::log(r21);
  for (int it = 0; it < 200; ++it) {
    const double q = std::log((std::pow(r21, p) - s) / (std::pow(r32, p) - s));
    const double next = std::abs(std::log(std::abs(e32 / e21)) + q) / std::log(r21);
    if (!std::isfinite(next)) break;
    const bool done = std::abs(next - p) < 1e-12 * std::max(1.0, p);
    p = next;
    if (done) break;
  }
  g.observed_order = p;
  const double r21p = std::pow(r21, p), r32p = std::pow(r32, p);
  g.extrapolated = (r21p * f1 - f2) / (r21p - 1.0);
  g.gci_fine = safety_factor * std::abs(e21 / f1) / (r21p - 1.0);
  g.gci_medium = f2 != 0 ? safety_factor * std::abs(e32 / f2) / (r32p - 1.0) : 0.0;
  return g;
}

}  // namespace wecopt::opt
