#pragma once
// Linear (Airy) regular wave travelling towards +x:
// eta = H/2 cos(kx - wt + e), z measured up from the still-water level.
#include <Eigen/Core>

#include "wecopt/waves/dispersion.hpp"

namespace wecopt::waves {

class AiryWave {
 public:
  explicit AiryWave(RegularWave wave, double phase = 0);

  double elevation(double x, double t) const;
  // Orbital velocity (u, w) at depth z in [-d, 0].
  Eigen::Vector2d velocity(double x, double z, double t) const;
  const RegularWave& wave() const { return wave_; }

 private:
  RegularWave wave_;
  double phase_;
};

}  // namespace wecopt::waves
