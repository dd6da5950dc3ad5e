#include "wecopt/waves/flap_paddle.hpp"

#include <cmath>
#include <numbers>

#include "wecopt/waves/paddle_transfer.hpp"
#include "wecopt/waves/validation.hpp"

namespace wecopt::waves {

namespace {

// Counter-clockwise quarter turn: J (x, z) = (-z, x).
Eigen::Vector2d quarter_turn(const Eigen::Vector2d& a) { return {-a.y(), a.x()}; }

// Clockwise rotation by phi, so that phi > 0 tilts the top towards +x.
Eigen::Vector2d rotate_clockwise(const Eigen::Vector2d& a, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {c * a.x() + s * a.y(), -s * a.x() + c * a.y()};
}

}  // namespace

FlapPaddle::FlapPaddle(HarmonicSeries angle, TanhRamp ramp, Eigen::Vector2d hinge, double depth,
                       FlapKinematics kinematics)
    : angle_(std::move(angle)), ramp_(ramp), hinge_(hinge), depth_(depth), kinematics_(kinematics) {
  require_positive("flap depth", depth);
}

FlapPaddle FlapPaddle::regular(const RegularWave& wave, Eigen::Vector2d hinge,
                               FlapKinematics kinematics) {
  const double theta0 = flap_angle_amplitude(wave.height, wave.kd(), wave.depth);  // (2.15)
  HarmonicSeries angle({{theta0, wave.omega, std::numbers::pi / 2}});               // (2.16)
  return FlapPaddle(std::move(angle), TanhRamp(wave.omega), hinge, wave.depth, kinematics);
}

FlapPaddle FlapPaddle::irregular(const IrregularSea& sea, Eigen::Vector2d hinge, double ramp_rate,
                                 FlapKinematics kinematics) {
  std::vector<Harmonic> terms;
  for (const auto& c : sea.components) {
    const double s = flap_component_amplitude(2 * c.amplitude, c.wave_number * sea.depth);  // (2.21)
    terms.push_back({std::atan(s / sea.depth), c.omega, c.phase});
  }
  return FlapPaddle(HarmonicSeries(std::move(terms)), TanhRamp(ramp_rate), hinge, sea.depth,
                    kinematics);
}

TimeDerivatives FlapPaddle::swl_displacement(double t, const TimeDerivatives& correction) const {
  const Eigen::Vector2d swl_point = hinge_ + Eigen::Vector2d(0, depth_);
  const auto p = wall_point(swl_point, t, correction);
  return {p.position.x() - swl_point.x(), p.velocity.x(), p.acceleration.x()};
}

WallPointKinematics FlapPaddle::wall_point(const Eigen::Vector2d& r0, double t,
                                           const TimeDerivatives& correction) const {
  const Eigen::Vector2d arm = r0 - hinge_;
  const TimeDerivatives extra{correction.value / depth_, correction.rate / depth_, correction.acceleration / depth_};
  WallPointKinematics k;
  if (kinematics_ == FlapKinematics::exact_rotation) {
    TimeDerivatives phi = rotation_angle(t);
    phi.value += extra.value, phi.rate += extra.rate, phi.acceleration += extra.acceleration;
    const Eigen::Vector2d p = rotate_clockwise(arm, phi.value);
    // d/dt of a clockwise rotation: v = -phi' J p, a = -phi'' J p - phi'^2 p.
    k.position = hinge_ + p;
    k.velocity = -phi.rate * quarter_turn(p);
    k.acceleration = -phi.acceleration * quarter_turn(p) - phi.rate * phi.rate * p;
    return k;
  }
  const TimeDerivatives theta = angle_.at(t);
  const TimeDerivatives sin_theta{std::sin(theta.value), std::cos(theta.value) * theta.rate,
                                  -std::sin(theta.value) * theta.rate * theta.rate +
                                      std::cos(theta.value) * theta.acceleration};
  TimeDerivatives x = sin_theta * ramp_.at(t);  // (2.16), per unit z0
  x.value += extra.value, x.rate += extra.rate, x.acceleration += extra.acceleration;
  k.position = r0 + Eigen::Vector2d(arm.y() * x.value, 0);
  k.velocity = {arm.y() * x.rate, 0};
  k.acceleration = {arm.y() * x.acceleration, 0};
  return k;
}

}  // namespace wecopt::waves
