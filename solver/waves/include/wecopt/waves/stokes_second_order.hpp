#pragma once
// Stokes second-order regular wave travelling towards +x, (6.17)-(6.19)
// (Dean & Dalrymple 1991, ch. 11), z measured up from the still-water level.
#include <Eigen/Core>

#include "wecopt/waves/dispersion.hpp"

namespace wecopt::waves {

class StokesSecondOrder {
 public:
  explicit StokesSecondOrder(RegularWave wave, double phase = 0);

  double elevation(double x, double t) const;                       // (6.17)
  Eigen::Vector2d velocity(double x, double z, double t) const;     // (6.18), (6.19)
  // The second-order elevation amplitude H^2 k/16 cosh(kd)(2+cosh 2kd)/sinh^3(kd).
  double second_harmonic_amplitude() const;
  const RegularWave& wave() const { return wave_; }

 private:
  RegularWave wave_;
  double phase_;
};

}  // namespace wecopt::waves
