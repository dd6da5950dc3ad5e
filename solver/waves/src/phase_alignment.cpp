#include "wecopt/waves/phase_alignment.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include "wecopt/waves/amplitude_spectrum.hpp"

namespace wecopt::waves {

double matching_wave_phase(const UniformRecord& record, const RegularWave& wave, double x) {
  // The record holds A cos(wt + p); cos(kx - wt + e) = cos(wt - kx - e), so
  // e = -p - kx.
  const double p = std::arg(complex_amplitude_at(record, wave.frequency()));
  return std::remainder(-p - wave.wave_number * x, 2 * std::numbers::pi);
}

}  // namespace wecopt::waves
