#include <cmath>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

#include "wecopt/waves/flap_paddle.hpp"
#include "wecopt/waves/jonswap.hpp"
#include "wecopt/waves/paddle_transfer.hpp"
#include "wecopt/waves/piston_paddle.hpp"

using namespace wecopt::waves;
using Eigen::Vector2d;

namespace {

constexpr double pi = std::numbers::pi;

// Central differences of position give velocity, of velocity acceleration;
// errors ~ h^2 |x'''| / 6 ~ 1e-11 here, tolerances 1e-7 relative to the
// motion's scale.
template <class Paddle>
void expect_consistent_derivatives(const Paddle& paddle, const Vector2d& r0, double scale) {
  const double h = 1e-5;
  for (double t : {0.05, 0.37, 1.9, 7.3}) {
    const auto k = paddle.wall_point(r0, t);
    const Vector2d v_fd = (paddle.position(r0, t + h) - paddle.position(r0, t - h)) / (2 * h);
    const Vector2d a_fd = (paddle.velocity(r0, t + h) - paddle.velocity(r0, t - h)) / (2 * h);
    EXPECT_NEAR((k.velocity - v_fd).norm(), 0.0, 1e-7 * scale) << "t = " << t;
    EXPECT_NEAR((k.acceleration - a_fd).norm(), 0.0, 1e-6 * scale) << "t = " << t;
  }
}

IrregularSea table32_case1_sea(int count) {
  // Table 3.2 case 1: d = 1 m, band 0.35-2.00 Hz, fp = 0.60 Hz.
  const JonswapSpectrum spectrum({.peak_frequency = 0.6});
  return discretise_spectrum(spectrum, {0.35, 2.0}, count, 1.0, 42);
}

}  // namespace

TEST(FlapPaddle, VelocityAndAccelerationAreTheDerivativesOfPosition) {
  const auto wave = RegularWave::from_wavelength(0.05, 0.5, 0.5);
  const Vector2d hinge(0.0, 0.0);
  for (auto mode : {FlapKinematics::exact_rotation, FlapKinematics::small_angle}) {
    const auto flap = FlapPaddle::regular(wave, hinge, mode);
    expect_consistent_derivatives(flap, {0.01, 0.45}, 0.015 * wave.omega * wave.omega);
    const auto irregular = FlapPaddle::irregular(table32_case1_sea(50), hinge, 2 * pi * 0.6, mode);
    expect_consistent_derivatives(irregular, {-0.02, 0.8}, 0.1 * 30);
  }
}

TEST(FlapPaddle, StrokeAtStillWaterLevelIsThatOf215) {
  // lambda = d = 0.5 m, H = 0.05 m (Table 3.1). At t = 10 T the ramp is
  // tanh(20 pi) = 1 and cos(wt) = 1: the SWL point is at d sin(theta0) in
  // both kinematics, theta0 = atan(s/d) of (2.15). Tolerance 1e-12 m.
  const auto wave = RegularWave::from_wavelength(0.05, 0.5, 0.5);
  const double s = flap_half_stroke(0.05, wave.kd());
  const double theta0 = std::atan(s / 0.5);
  for (auto mode : {FlapKinematics::exact_rotation, FlapKinematics::small_angle}) {
    const auto flap = FlapPaddle::regular(wave, {0.0, 0.0}, mode);
    EXPECT_NEAR(flap.swl_displacement(10 * wave.period()).value, 0.5 * std::sin(theta0), 1e-12);
    EXPECT_NEAR(flap.angle(10 * wave.period()).value, theta0, 1e-12);
  }
  // d sin(atan(s/d)) differs from s by s theta0^2 / 2: 0.04 % here.
  EXPECT_NEAR(0.5 * std::sin(theta0) / s, 1.0, 5e-4);
}

TEST(FlapPaddle, ExactRotationKeepsDistanceToHingeSmallAngleKeepsHeight) {
  const auto wave = RegularWave::from_period(0.16, 1.5, 1.1);
  const Vector2d hinge(0.2, -1.1), r0(0.24, 0.1);
  const auto exact = FlapPaddle::regular(wave, hinge, FlapKinematics::exact_rotation);
  const auto small = FlapPaddle::regular(wave, hinge, FlapKinematics::small_angle);
  for (double t : {0.1, 0.8, 3.3}) {
    EXPECT_NEAR((exact.position(r0, t) - hinge).norm(), (r0 - hinge).norm(), 1e-14);
    EXPECT_DOUBLE_EQ(small.position(r0, t).y(), r0.y());
    // The two agree to first order in theta: within theta0^2 |r0 - hinge|.
    const double theta0 = exact.angle(0).value;
    EXPECT_NEAR((exact.position(r0, t) - small.position(r0, t)).norm(), 0.0,
                theta0 * theta0 * (r0 - hinge).norm());
  }
  // Positive angle tilts the top towards +x, into the tank.
  EXPECT_GT(exact.position(r0, wave.period() * 0.01).x(), r0.x());
}

TEST(FlapPaddle, AtRestUntilTheStart) {
  const auto flap = FlapPaddle::regular(RegularWave::from_period(0.1, 1.0, 1.0), {0, 0});
  const Vector2d r0(0.0, 0.9);
  const auto k = flap.wall_point(r0, 0.0);
  EXPECT_EQ(k.position, r0);
  EXPECT_EQ(k.velocity, Vector2d::Zero());
  const auto before = flap.wall_point(r0, -1.0);
  EXPECT_EQ(before.position, r0);
}

TEST(FlapPaddle, IrregularStrokeFollows221) {
  // With the ramp at 1, the SWL displacement is d sin(sum atan(s_i/d) sin(.))
  // against (2.21)'s sum s_i sin(.): equal to the angles' cubic terms.
  const auto sea = table32_case1_sea(80);
  const auto flap = FlapPaddle::irregular(sea, {0, 0}, 2 * pi * 0.6, FlapKinematics::small_angle);
  EXPECT_EQ(flap.swl_displacement(0.0).value, 0.0);
  double worst = 0, scale = 0;
  for (double t = 30; t < 60; t += 0.37) {
    double series = 0;
    for (const auto& c : sea.components)
      series += flap_component_amplitude(2 * c.amplitude, c.wave_number * sea.depth) * std::sin(c.omega * t + c.phase);
    worst = std::max(worst, std::abs(flap.swl_displacement(t).value - series));
    scale = std::max(scale, std::abs(series));
  }
  // Stroke/depth is about 0.07, so the cubic terms are below 0.3 %.
  EXPECT_LT(worst, 3e-3 * scale);
}

TEST(PistonPaddle, RegularStrokeIsHalfOf220AndDerivativesAreExact) {
  const auto wave = RegularWave::from_period(0.1, 2.0, 1.0);
  const auto piston = PistonPaddle::regular(wave);
  const double s = wave.height / piston_stroke_ratio(wave.kd()) / 2;
  EXPECT_NEAR(piston.displacement(10 * wave.period()).value, s, 1e-12);
  const Vector2d r0(0.0, -0.3);
  EXPECT_DOUBLE_EQ(piston.position(r0, 1.234).y(), r0.y());
  EXPECT_DOUBLE_EQ(piston.position(r0, 1.234).x() - r0.x(), piston.displacement(1.234).value);
  expect_consistent_derivatives(piston, r0, s * wave.omega * wave.omega);
  const auto irregular = PistonPaddle::irregular(table32_case1_sea(40), 2 * pi * 0.6);
  EXPECT_EQ(irregular.displacement(0.0).value, 0.0);
  expect_consistent_derivatives(irregular, r0, 0.1 * 30);
}
