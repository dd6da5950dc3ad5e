#include "wecopt/waves/wave_energy.hpp"

#include <cmath>

#include "wecopt/waves/validation.hpp"

namespace wecopt::waves {

double energy_density(double height, double rho, double g) {
  require_non_negative("wave height H", height);
  return rho * g * height * height / 8;
}

double wave_power_per_metre(const RegularWave& wave, double rho) {
  const double H = wave.height, k = wave.wave_number;
  const double two_kd = 2 * wave.kd();
  const double shoaling = std::isinf(two_kd) ? 1.0 : 1 + two_kd / std::sinh(two_kd);
  return rho * wave.g * H * H / 16 * wave.omega / k * shoaling;  // (6.9)
}

double stokes_incident_power(const RegularWave& wave, double rho) {
  const double H = wave.height, k = wave.wave_number, d = wave.depth;
  const double second_order = 1 + 9.0 / 64 * H * H / (std::pow(k, 4) * std::pow(d, 6));
  return wave_power_per_metre(wave, rho) * second_order;  // (5.6)
}

}  // namespace wecopt::waves
