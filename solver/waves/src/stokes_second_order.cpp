#include "wecopt/waves/stokes_second_order.hpp"

#include <cmath>

#include "wecopt/waves/validation.hpp"

namespace wecopt::waves {

StokesSecondOrder::StokesSecondOrder(RegularWave wave, double phase) : wave_(wave), phase_(phase) {
  // The printed expressions overflow in sinh^4(kd) long before kd = 300;
  // a second-order wave that deep is linear in all but name.
  require_in_range("kd of a Stokes second-order wave", wave.kd(), 1e-6, 300.0);
}

double StokesSecondOrder::second_harmonic_amplitude() const {
  const double kd = wave_.kd(), H = wave_.height, k = wave_.wave_number;
  const double s = std::sinh(kd);
  return H * H * k / 16 * std::cosh(kd) / (s * s * s) * (2 + std::cosh(2 * kd));  // (6.17)
}

double StokesSecondOrder::elevation(double x, double t) const {
  const double theta = wave_.wave_number * x - wave_.omega * t + phase_;
  return wave_.amplitude() * std::cos(theta) + second_harmonic_amplitude() * std::cos(2 * theta);  // (6.17)
}

Eigen::Vector2d StokesSecondOrder::velocity(double x, double z, double t) const {
  const double k = wave_.wave_number, d = wave_.depth, w = wave_.omega, H = wave_.height;
  const double theta = k * x - w * t + phase_;
  const double first = H / 2 * wave_.g * k / w / std::cosh(k * d);
  const double s = std::sinh(k * d);
  const double second = 3.0 / 16 * H * H * w * k / (s * s * s * s);
  return {first * std::cosh(k * (d + z)) * std::cos(theta) +
              second * std::cosh(2 * k * (d + z)) * std::cos(2 * theta),   // (6.18)
          first * std::sinh(k * (d + z)) * std::sin(theta) +
              second * std::sinh(2 * k * (d + z)) * std::sin(2 * theta)};  // (6.19)
}

}  // namespace wecopt::waves
