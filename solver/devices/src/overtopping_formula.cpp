#include "wecopt/devices/overtopping_formula.hpp"

#include <algorithm>
#include <cmath>

namespace wecopt::devices {

double overtopping_eq_4_1(double rc) { return 0.20 * std::exp(-2.6 * rc); }  // (4.1)
double overtopping_eq_4_2(double cot, double rc) {
  return (0.033 * cot + 0.062) * std::exp((1.08 * cot - 3.45) * rc);  // (4.2)
}
double overtopping_eq_4_3(double cot, double rc) { return 0.2 * std::exp((1.57 * cot - 4.88) * rc); }  // (4.3)
double overtopping_eq_4_4(double rc) { return 0.11 * std::exp(-1.85 * rc); }  // (4.4)

std::optional<OvertoppingPrediction> predicted_overtopping(double cot, double rc) {
  if (!(cot >= 0 && cot <= 2.75 && rc >= 0 && rc <= 2.0)) return std::nullopt;
  const bool low_freeboard = rc <= 0.8;
  const double steep = low_freeboard ? overtopping_eq_4_3(cot, rc) : overtopping_eq_4_2(cot, rc);
  const double mild = low_freeboard ? overtopping_eq_4_4(rc) : overtopping_eq_4_1(rc);
  const std::string steep_eq = low_freeboard ? "4.3" : "4.2", mild_eq = low_freeboard ? "4.4" : "4.1";
  if (cot <= 1.43) return OvertoppingPrediction{steep, steep_eq};
  if (cot >= 1.73) return OvertoppingPrediction{mild, mild_eq};
  return OvertoppingPrediction{std::min(steep, mild), "min(" + steep_eq + ", " + mild_eq + ")"};
}

}  // namespace wecopt::devices
