#include "wecopt/waves/active_absorption.hpp"

#include <cmath>
#include <numbers>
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
    s.filter_time = (2 * std::numbers::pi / omega) / 40;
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
    a.observe(t, eta, paddle_velocity(a.target_time(t)));
  }
  // Only the low-pass's small lag against the delayed target is left.
  EXPECT_LT(std::abs(a.correction(12).value), 0.02 * amplitude);
  EXPECT_LT(std::abs(a.reflected_elevation()), 0.03 * amplitude);
}

TEST(ActiveAbsorption, AReflectedWaveIsAnsweredWithMinusGainTimesItsElevationAtThePaddle) {
  const Tank tank;
  const double gain = flap_absorption_gain(tank.omega, tank.k * tank.depth);
  const auto s = tank.settings(gain);
  ActiveAbsorber a(s);
  const double ar = 0.01, dt = 5e-4, delay = s.probe_distance / s.celerity;
  // A reflected wave travelling towards the paddle (-x): at the probe now, at the paddle `delay` later.
  auto reflected_at_paddle = [&](double t) { return ar * std::cos(tank.omega * (t - delay)); };
  double max_error = 0;
  for (double t = 0; t < 20; t += dt) {
    a.observe(t, ar * std::cos(tank.omega * t), 0.0);
    if (t > 15) max_error = std::max(max_error, std::abs(a.correction(t).rate + gain * reflected_at_paddle(t)));
  }
  // Band fixed before the run: the low-pass (1.2 % in amplitude) and the
  // drift relaxation (3 % in quadrature) leave under 5 % of G a_r.
  EXPECT_LT(max_error, 0.05 * gain * ar);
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
    a.observe(t, offset * std::min(1.0, t / 5), 0.0);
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
  for (double t = 0; t < 3; t += 1e-3) a.observe(t, 0.01 * std::sin(5 * t), 0.0);
  std::stringstream buffer;
  a.save(buffer);
  b.load(buffer);
  for (double t = 3; t < 4; t += 1e-3) {
    a.observe(t, 0.01 * std::sin(5 * t), 0.0);
    b.observe(t, 0.01 * std::sin(5 * t), 0.0);
  }
  EXPECT_EQ(a.correction(4.0005).value, b.correction(4.0005).value);
  EXPECT_EQ(a.correction(4.0005).rate, b.correction(4.0005).rate);
}
