#pragma once
// A flap wavemaker hinged at the bottom of the tank, at the seaward (x-min)
// end, pushing waves towards +x. theta > 0 tilts its top towards +x.
//
// The motion is theta(t) = sum_i theta0_i sin(w_i t + e_i) with
// theta0_i = atan(s_i / d): for a regular wave one term with e = pi/2, which
// is (2.16)'s theta0 cos(wt) with s from (2.15); for an irregular sea s_i are
// the (2.21) amplitudes. The tanh ramp R(t) of (2.16) starts it from rest.
#include <Eigen/Core>

#include "wecopt/waves/dispersion.hpp"
#include "wecopt/waves/irregular_sea.hpp"
#include "wecopt/waves/time_signal.hpp"
#include "wecopt/waves/wall_point_kinematics.hpp"

namespace wecopt::waves {

enum class FlapKinematics {
  // Every wall point rotates rigidly about the hinge by R(t) theta(t).
  exact_rotation,
  // (2.16) as printed: x = x0 + z0 sin(theta(t)) R(t), z = z0 unchanged,
  // z0 measured from the hinge.
  small_angle,
};

class FlapPaddle {
 public:
  // `hinge` is on the tank bottom, `depth` the still-water depth above it.
  FlapPaddle(HarmonicSeries angle, TanhRamp ramp, Eigen::Vector2d hinge, double depth,
             FlapKinematics kinematics = FlapKinematics::exact_rotation);

  // Regular wave of (2.15)-(2.16); the ramp rate is the wave's omega.
  static FlapPaddle regular(const RegularWave& wave, Eigen::Vector2d hinge,
                            FlapKinematics kinematics = FlapKinematics::exact_rotation);
  // Irregular sea of (2.21). A ramp is needed: the series does not start at
  // zero (sum s_i sin e_i != 0), and the wall must not jump at t = 0.
  static FlapPaddle irregular(const IrregularSea& sea, Eigen::Vector2d hinge, double ramp_rate,
                              FlapKinematics kinematics = FlapKinematics::exact_rotation);

  // theta(t) of (2.16), before the ramp.
  TimeDerivatives angle(double t) const { return angle_.at(t); }
  // R(t) theta(t): the angle the flap actually has in exact_rotation.
  TimeDerivatives rotation_angle(double t) const { return ramp_.at(t) * angle_.at(t); }
  // Horizontal displacement of the material point at the still-water level;
  // `correction` is one added at that level (an absorbing paddle's), which
  // turns the flap by correction / depth more.
  TimeDerivatives swl_displacement(double t, const TimeDerivatives& correction = {}) const;

  // The wall point that is at r0 when the flap is vertical (t <= 0).
  WallPointKinematics wall_point(const Eigen::Vector2d& r0, double t, const TimeDerivatives& correction = {}) const;
  Eigen::Vector2d position(const Eigen::Vector2d& r0, double t) const { return wall_point(r0, t).position; }
  Eigen::Vector2d velocity(const Eigen::Vector2d& r0, double t) const { return wall_point(r0, t).velocity; }
  Eigen::Vector2d acceleration(const Eigen::Vector2d& r0, double t) const {
    return wall_point(r0, t).acceleration;
  }

  const Eigen::Vector2d& hinge() const { return hinge_; }
  double depth() const { return depth_; }
  FlapKinematics kinematics() const { return kinematics_; }
  const HarmonicSeries& angle_series() const { return angle_; }

 private:
  HarmonicSeries angle_;
  TanhRamp ramp_;
  Eigen::Vector2d hinge_;
  double depth_;
  FlapKinematics kinematics_;
};

}  // namespace wecopt::waves
