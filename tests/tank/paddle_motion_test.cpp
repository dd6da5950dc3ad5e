// The paddles a case file asks for move exactly as wecopt_waves' FlapPaddle
// and PistonPaddle (the reference, tested against Dean & Dalrymple in
// tests/waves), and the waves section sets c0's group velocity and the
// celerity of (2.14) from the dispersion relation. Tolerance: 1e-12 m
// (the same arithmetic, only the Vec2/Eigen conversion in between).
#include <gtest/gtest.h>

#include "tank_case.hpp"
#include "wecopt/solver/case.hpp"
#include "wecopt/solver/paddle_motion.hpp"
#include "wecopt/solver/wave_tank.hpp"
#include "wecopt/waves/dispersion.hpp"
#include "wecopt/waves/jonswap.hpp"

using namespace wecopt;

namespace {
const nlohmann::json regular = {{"regular", {{"height", 0.03}, {"period", 0.6}}}, {"min_particles_per_height", 2}};
const nlohmann::json irregular = {
    {"irregular", {{"peak_frequency", 0.9}, {"band", {0.5, 2.0}}, {"components", 40}, {"seed", 7}, {"hm0", 0.04}}},
    {"min_particles_per_height", 2}};
}  // namespace

TEST(PaddleMotion, FlapFollowsTheWavesLibrary) {
  register_wave_tank();
  const Case c = parse_case(flap_tank_json({}, regular));
  const auto wave = waves::RegularWave::from_period(0.03, 0.6, 0.25);
  const auto reference = waves::FlapPaddle::regular(wave, {0, 0});
  const auto& motion = *c.walls[0].motion;
  for (double t : {0.0, 0.05, 0.3, 1.7})
    for (Vec2 r0 : {Vec2{-0.006, 0.1}, Vec2{-0.044, 0.36}, Vec2{-0.019, 0.006}}) {
      const auto k = reference.wall_point({r0.x, r0.z}, t);
      EXPECT_NEAR(motion.position(r0, t).x, k.position.x(), 1e-12);
      EXPECT_NEAR(motion.position(r0, t).z, k.position.y(), 1e-12);
      EXPECT_NEAR(motion.velocity(r0, t).x, k.velocity.x(), 1e-12);
      EXPECT_NEAR(motion.acceleration(r0, t).z, k.acceleration.y(), 1e-12);
    }
  EXPECT_DOUBLE_EQ(c.max_group_velocity, waves::group_velocity(wave.wave_number, 0.25));
  EXPECT_DOUBLE_EQ(c.wave_celerity, waves::phase_celerity(wave.wave_number, 0.25));
  EXPECT_DOUBLE_EQ(speed_of_sound(c), 25 * c.max_group_velocity);  // physics notes: c0 = 25 max c_g
}

TEST(PaddleMotion, PistonFollowsTheWavesLibraryForAJonswapSea) {
  register_wave_tank();
  const Case c = parse_case(piston_tank_json({}, irregular));
  waves::JonswapParameters p;
  p.peak_frequency = 0.9;
  const auto spectrum = waves::JonswapSpectrum(p).scaled_to_hm0(0.04, {0.5, 2.0});
  const auto sea = waves::discretise_spectrum(spectrum, {0.5, 2.0}, 40, 0.25, 7);
  const auto reference = waves::PistonPaddle::irregular(sea, 2 * std::numbers::pi * 0.9);
  const auto& motion = *c.walls[0].motion;
  for (double t : {0.0, 0.4, 2.5, 11.0}) {
    const Vec2 r0{-0.03, 0.2};
    const auto k = reference.wall_point({r0.x, r0.z}, t);
    EXPECT_NEAR(motion.position(r0, t).x, k.position.x(), 1e-12);
    EXPECT_NEAR(motion.velocity(r0, t).x, k.velocity.x(), 1e-12);
    EXPECT_NEAR(motion.acceleration(r0, t).x, k.acceleration.x(), 1e-12);
    EXPECT_DOUBLE_EQ(motion.position(r0, t).z, r0.z);
  }
  EXPECT_DOUBLE_EQ(c.max_group_velocity, sea.max_group_velocity());
  // The seed is part of the case's identity, so a run can be repeated.
  EXPECT_EQ(c.canonical["waves"]["irregular"]["seed"], 7);
}

TEST(PaddleMotion, DepthIsTheStillWaterAboveTheHinge) {
  register_wave_tank();
  auto j = flap_tank_json({}, regular);
  const Case c = parse_case(j);
  EXPECT_DOUBLE_EQ(c.canonical["waves"]["depth"].get<double>(), 0.25);
  j["waves"]["depth"] = 0.3;  // an explicit depth overrides the derived one
  const Case d = parse_case(j);
  const auto wave = waves::RegularWave::from_period(0.03, 0.6, 0.3);
  EXPECT_DOUBLE_EQ(d.wave_celerity, waves::phase_celerity(wave.wave_number, 0.3));
}

TEST(PaddleMotion, AnUndrivenPaddleStaysAtRestAndSaysWhy) {
  // parse_case refuses such a case (waves_section_test); the motion itself
  // stays at rest and names its field.
  const PaddleMotion flap(PaddleKind::flap, {0, 0}, "/walls/0/motion");
  const Vec2 r0{-0.01, 0.2};
  EXPECT_EQ(flap.position(r0, 1.0).x, r0.x);
  EXPECT_EQ(flap.velocity(r0, 1.0).x, 0.0);
  ASSERT_TRUE(flap.unready().has_value());
  EXPECT_EQ(flap.unready()->field, "/walls/0/motion/type");
}
