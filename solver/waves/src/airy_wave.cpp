#include "wecopt/waves/airy_wave.hpp"

#include <cmath>

namespace wecopt::waves {

AiryWave::AiryWave(RegularWave wave, double phase) : wave_(wave), phase_(phase) {}

double AiryWave::elevation(double x, double t) const {
  return wave_.amplitude() * std::cos(wave_.wave_number * x - wave_.omega * t + phase_);
}

Eigen::Vector2d AiryWave::velocity(double x, double z, double t) const {
  const double k = wave_.wave_number, d = wave_.depth;
  const double theta = k * x - wave_.omega * t + phase_;
  // cosh(k(d+z))/sinh(kd) written as exponentials of k z and -k(2d+z), so
  // that deep water does not overflow.
  const double decay_up = std::exp(k * z), decay_down = std::exp(-k * (2 * d + z));
  const double sinh_ratio = 1 - std::exp(-2 * k * d);
  const double ch = (decay_up + decay_down) / sinh_ratio;
  const double sh = (decay_up - decay_down) / sinh_ratio;
  const double a_omega = wave_.amplitude() * wave_.omega;
  return {a_omega * ch * std::cos(theta), a_omega * sh * std::sin(theta)};
}

}  // namespace wecopt::waves
