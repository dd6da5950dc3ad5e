#include "wecopt/waves/breaking_limit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "wecopt/waves/validation.hpp"

namespace wecopt::waves {

double miche_breaking_steepness(double kd) {
  require_positive("kd", kd);
  return 0.142 * std::tanh(kd);
}

std::optional<std::string> breaking_violation(double height, double wavelength, double depth) {
  require_positive("wave height H", height);
  require_positive("wavelength lambda", wavelength);
  require_positive("depth", depth);
  const double kd = 2 * std::numbers::pi / wavelength * depth;
  const double steepness = height / wavelength;
  const double miche = miche_breaking_steepness(kd);
  const double limit = std::min(miche, deep_water_breaking_steepness);
  if (steepness <= limit) return std::nullopt;
  std::ostringstream why;
  why << "wave too steep, it would break: H/lambda = " << height << " / " << wavelength << " = "
      << steepness << " exceeds ";
  if (miche <= deep_water_breaking_steepness) {
    why << "the Miche limit 0.142 tanh(kd) = " << miche << " (kd = " << kd << ")";
  } else {
    why << "the deep-water limit 1/7";
  }
  why << "; wave height H must be <= " << limit * wavelength << " m for this wavelength and depth";
  return why.str();
}

}  // namespace wecopt::waves
