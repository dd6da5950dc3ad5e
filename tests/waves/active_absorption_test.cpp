#include "wecopt/waves/active_absorption.hpp"

#include <cmath>
#include <numbers>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "wecopt/waves/dispersion.hpp"

using namespace wecopt::waves;

namespace {

constexpr double g = 9.81;

struct Tank {
  double depth = 0.5, omega = 2 * std::numbers::pi / 1.2;
  double k = wave_number(omega, depth, g);
  double c = phase_celerity(k, depth, g);
  AbsorberSettings settings(double gain) const {
    AbsorberSettings s;
    s.gain = gain;
    s.probe_distance = 0.05;
    s.celerity = c;
    s.filter_time = (2 * std::numbers::pi / omega) / 100;
    s.drift_time = 5 * (2 * std::numbers::pi / omega);
    s.period = 2 * std::numbers::pi / omega;
    return s;
  }
};

}  // namespace

TEST(ActiveAbsorption, GainsReachTheLongWaveGainsOfAwasInShallowWater) {
  const double d = 1.0, kd = 0.02, omega = kd / d * std::sqrt(g * d);  // c = sqrt(g d)
  EXPECT_NEAR(flap_absorption_gain(omega, kd) / (2 * std::sqrt(g / d)), 1.0, 1e-3);
  EXPECT_NEAR(piston_absorption_gain(omega, kd) / std::sqrt(g / d), 1.0, 1e-3);
  // Deep water: a piston makes H = 2 S, so U = omega S / 2 per a = S gives omega / 2.
  EXPECT_NEAR(piston_absorption_gain(3.0, 20.0), 1.5, 1e-9);
}

TEST(ActiveAbsorption, TheWaveThePaddleMakesNeedsNoCorrection) {
  const Tank tank;
  const double gain = piston_absorption_gain(tank.omega, tank.k * tank.depth);
  ActiveAbsorber a(tank.settings(gain));
  const double amplitude = 0.02, dt = 1e-3;
  auto paddle_velocity = [&](double t) { return t < 0 ? 0.0 : gain * amplitude * std::sin(tank.omega * t); };
  for (double t = 0; t < 12; t += dt) {
    // The probe sees the paddle's wave once it has travelled there.
    const double eta = paddle_velocity(t - tank.settings(gain).probe_distance / tank.c) / gain;
    a.observe(t, eta, 0.0, paddle_velocity(a.target_time(t)));
  }
  // Only the low-pass's small lag against the delayed target is left.
  EXPECT_LT(std::abs(a.correction(12).value), 0.02 * amplitude);
  EXPECT_LT(std::abs(a.reflected_elevation()), 0.03 * amplitude);
}

TEST(ActiveAbsorption, AReflectedWaveIsAnsweredWithMinusGainTimesItsElevation) {
  const Tank tank;
  const double gain = flap_absorption_gain(tank.omega, tank.k * tank.depth);
  ActiveAbsorber a(tank.settings(gain));
  const double ar = 0.01, dt = 5e-4;
  auto reflected = [&](double t) { return ar * std::cos(tank.omega * t); };
  double max_error = 0;
  for (double t = 0; t < 20; t += dt) {
    a.observe(t, reflected(t), 0.0, 0.0);
    if (t > 15) max_error = std::max(max_error, std::abs(a.correction(t).rate + gain * reflected(t)));
  }
  // Band: the low-pass lags by atan(omega T / 100) = 3.6 degrees (6.3 % of
  // G a_r), the drift relaxation adds 3 % in quadrature: under 8 %.
  EXPECT_LT(max_error, 0.08 * gain * ar);
}

TEST(ActiveAbsorption, ARidingProbeDoesNotReadItsOwnMotionAsAReflection) {
  // The probe rides X(t) ahead on a progressive wave eta = a cos(k x - w t)
  // that the paddle makes exactly: without the slope term it would read a
  // mean of a k X_0 / 2, integrated into a drift.
  const Tank tank;
  const double gain = piston_absorption_gain(tank.omega, tank.k * tank.depth);
  const auto s = tank.settings(gain);
  ActiveAbsorber a(s);
  const double amplitude = 0.02, stroke = gain * amplitude / tank.omega;  // X = X0 sin(w t), U = G eta
  double largest = 0;
  for (double t = 0; t < 30; t += 5e-4) {
    const double x = s.probe_distance + stroke * std::sin(tank.omega * t);
    const double eta = amplitude * std::cos(tank.k * x - tank.omega * t);
    a.observe(t, eta, stroke * std::sin(tank.omega * t),
              gain * amplitude * std::cos(tank.omega * a.target_time(t)));
    if (t > 10) largest = std::max(largest, std::abs(a.correction(t).value));
  }
  // X d(eta)/dx is a k X0 / 2 (1 - cos 2 w t) here. Its mean the running mean
  // would take out anyway; its second harmonic it would not, and integrated
  // into the paddle that is G a k X0 / (4 w). With the slope term what is
  // left is of higher order in k X0: under 0.3 of that.
  const double second_harmonic = gain * amplitude * tank.k * stroke / (4 * tank.omega);
  std::printf("largest correction %.3g m; the riding probe's second harmonic alone %.3g m\n", largest,
              second_harmonic);
  EXPECT_LT(largest, 0.3 * second_harmonic);
}

TEST(ActiveAbsorption, AMeanLevelOffsetDoesNotMakeThePaddleWander) {
  const Tank tank;
  const double gain = piston_absorption_gain(tank.omega, tank.k * tank.depth);
  const auto s = tank.settings(gain);
  ActiveAbsorber a(s);
  const double offset = 0.005;  // the set-down, or a lattice that settled
  double largest = 0;
  for (double t = 0; t < 100; t += 1e-3) {
    // A level that rises by `offset` over 5 s and stays: only its rise, over the
    // period the running mean lags it, reaches the paddle.
    a.observe(t, offset * std::min(1.0, t / 5), 0.0, 0.0);
    largest = std::max(largest, std::abs(a.correction(t).value));
  }
  // While the level rises the mean over one period lags it by offset T / 10 s,
  // which the paddle integrates over the 5 s: at most G offset T / 2 (less the
  // drift relaxation). Without the running mean the paddle would settle at
  // G offset drift_time, ten times that.
  EXPECT_LT(largest, 0.5 * gain * offset * s.period);
  EXPECT_LT(std::abs(a.correction(100).value), 1e-3 * offset);
}

TEST(ActiveAbsorption, ACheckpointRestoresTheControllerExactly) {
  const Tank tank;
  const double gain = piston_absorption_gain(tank.omega, tank.k * tank.depth);
  ActiveAbsorber a(tank.settings(gain)), b(tank.settings(gain));
  for (double t = 0; t < 3; t += 1e-3) a.observe(t, 0.01 * std::sin(5 * t), 0.0, 0.0);
  std::stringstream buffer;
  a.save(buffer);
  b.load(buffer);
  for (double t = 3; t < 4; t += 1e-3) {
    a.observe(t, 0.01 * std::sin(5 * t), 0.0, 0.0);
    b.observe(t, 0.01 * std::sin(5 * t), 0.0, 0.0);
  }
  EXPECT_EQ(a.correction(4.0005).value, b.correction(4.0005).value);
  EXPECT_EQ(a.correction(4.0005).rate, b.correction(4.0005).rate);
}
