#pragma once
// A piston wavemaker at the seaward (x-min) end: every wall point moves by
// the same horizontal displacement X(t) = R(t) sum_i s_i sin(w_i t + e_i),
// s_i from (2.22) (for a regular wave one term, e = pi/2, s = S/2 of (2.20)),
// with the tanh start-up ramp R(t) of (2.16).
#include <Eigen/Core>

#include "wecopt/waves/dispersion.hpp"
#include "wecopt/waves/irregular_sea.hpp"
#include "wecopt/waves/time_signal.hpp"
#include "wecopt/waves/wall_point_kinematics.hpp"

namespace wecopt::waves {

class PistonPaddle {
 public:
  PistonPaddle(HarmonicSeries displacement, TanhRamp ramp);

  // Regular wave: stroke from (2.20), ramp rate omega.
  static PistonPaddle regular(const RegularWave& wave);
  // Irregular sea of (2.22); the ramp keeps the wall from jumping at t = 0.
  static PistonPaddle irregular(const IrregularSea& sea, double ramp_rate);

  // X(t): the same at the still-water level as everywhere on the piston.
  TimeDerivatives displacement(double t) const { return ramp_.at(t) * displacement_.at(t); }
  TimeDerivatives swl_displacement(double t) const { return displacement(t); }

  // `correction` is added to X(t) (an absorbing paddle's).
  WallPointKinematics wall_point(const Eigen::Vector2d& r0, double t, const TimeDerivatives& correction = {}) const;
  Eigen::Vector2d position(const Eigen::Vector2d& r0, double t) const { return wall_point(r0, t).position; }
  Eigen::Vector2d velocity(const Eigen::Vector2d& r0, double t) const { return wall_point(r0, t).velocity; }
  Eigen::Vector2d acceleration(const Eigen::Vector2d& r0, double t) const {
    return wall_point(r0, t).acceleration;
  }
  const HarmonicSeries& displacement_series() const { return displacement_; }

 private:
  HarmonicSeries displacement_;
  TanhRamp ramp_;
};

}  // namespace wecopt::waves
