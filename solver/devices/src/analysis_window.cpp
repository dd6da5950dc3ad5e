#include "wecopt/devices/analysis_window.hpp"

#include <cmath>

namespace wecopt::devices {

double integrate_in_window(const std::vector<double>& t, const std::vector<double>& y, AnalysisWindow window,
                           double* duration) {
  double sum = 0, covered = 0;
  const std::size_t n = std::min(t.size(), y.size());
  for (std::size_t i = 1; i < n; ++i) {
    if (t[i - 1] < window.start - 1e-12 || t[i] > window.end + 1e-12) continue;
    if (std::isnan(y[i - 1]) || std::isnan(y[i])) continue;
    const double dt = t[i] - t[i - 1];
    sum += 0.5 * (y[i - 1] + y[i]) * dt;
    covered += dt;
  }
  if (duration) *duration = covered;
  return sum;
}

double mean_in_window(const std::vector<double>& t, const std::vector<double>& y, AnalysisWindow window) {
  double covered = 0;
  const double sum = integrate_in_window(t, y, window, &covered);
  return covered > 0 ? sum / covered : std::nan("");
}

}  // namespace wecopt::devices
