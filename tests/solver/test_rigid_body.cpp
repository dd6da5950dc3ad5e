// The rigid-body update on its own, without fluid: the impulse form of
// (6.4)-(6.6) as the physics notes read it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "wecopt/solver/rigid_body.hpp"

namespace wecopt {
namespace {

constexpr double dx = 0.01;

BodySpec box(BodyFreedom dof) {
  BodySpec s;
  s.name = "box";
  s.polygon = {{0.2, 0.3}, {0.4, 0.3}, {0.4, 0.4}, {0.2, 0.4}};
  s.density = 500;
  s.dof = dof;
  if (dof == BodyFreedom::roll) s.hinge = Vec2{0.3, 0.35};
  return s;
}

RigidBody make(const BodySpec& s, Vec2 g) {
  const auto lattice = body_lattice(s.polygon, 0, dx);
  return RigidBody(s, lattice, lattice, g);
}

// Steps a body through the predictor-corrector with a load held constant.
void step(RigidBody& b, double dt, Vec2 force, double moment_about_origin) {
  b.set_fluid_load(force, moment_about_origin);
  b.predict(0.5 * dt);
  b.set_fluid_load(force, moment_about_origin);
  b.correct(dt);
}

TEST(RigidBody, MassAndInertiaAreTheParticleSums) {
  const RigidBody b = make(box(BodyFreedom::free), {0, -9.81});
  // The 0.2 m x 0.1 m box at density 500: M = 10 kg/m exactly (polygon
  // area), I = M (a^2 + b^2) / 12 = 0.04167 for the continuum; the 20 x 10
  // lattice gives M (a^2 + b^2 - 2 dx^2) / 12 = 0.04150.
  EXPECT_NEAR(b.mass(), 10.0, 1e-12);
  EXPECT_NEAR(b.inertia(), 10.0 * (0.04 + 0.01 - 2 * dx * dx) / 12, 1e-12);
  EXPECT_NEAR(b.centre_of_mass().x, 0.3, 1e-12);
  EXPECT_NEAR(b.centre_of_mass().z, 0.35, 1e-12);
}

TEST(RigidBody, IsolatedBodyChangesVelocityOnlyByGravity) {
  RigidBody b = make(box(BodyFreedom::free), {0, -9.81});
  const double dt = 1e-3;
  for (int k = 0; k < 100; ++k) step(b, dt, {0, 0}, 0);
  // Exact for a constant acceleration: v = g t, z = z0 + g t^2 / 2.
  EXPECT_NEAR(b.velocity().x, 0, 1e-15);
  EXPECT_NEAR(b.velocity().z, -9.81 * 0.1, 1e-12);
  EXPECT_NEAR(b.centre_of_mass().z, 0.35 - 0.5 * 9.81 * 0.01, 1e-12);
  EXPECT_NEAR(b.angular_velocity(), 0, 1e-15);
}

TEST(RigidBody, TwoBodiesExchangingEqualAndOppositeLoadsConserveMomentum) {
  BodySpec heavy = box(BodyFreedom::free), light = box(BodyFreedom::free);
  heavy.density = 900;
  light.polygon = {{0.5, 0.3}, {0.6, 0.3}, {0.6, 0.4}, {0.5, 0.4}};
  RigidBody a = make(heavy, {0, 0}), b = make(light, {0, 0});
  const double dt = 1e-3;
  for (int k = 0; k < 50; ++k) {
    const Vec2 f{3.0 * std::sin(0.1 * k), -2.0};  // what a gives b, at the point between them
    const Vec2 at{0.45, 0.35};
    step(a, dt, -f, cross(at, -f));
    step(b, dt, f, cross(at, f));
  }
  const Vec2 p = a.momentum() + b.momentum();
  EXPECT_NEAR(p.x, 0, 1e-13);
  EXPECT_NEAR(p.z, 0, 1e-13);
  EXPECT_GT(norm(b.momentum()), 0.05);  // the bodies did move
}

TEST(RigidBody, HeaveBodyMovesVerticallyOnly) {
  RigidBody b = make(box(BodyFreedom::heave), {0, -9.81});
  for (int k = 0; k < 20; ++k) step(b, 1e-3, {5.0, 120.0}, 3.0);
  EXPECT_EQ(b.velocity().x, 0);
  EXPECT_EQ(b.angular_velocity(), 0);
  EXPECT_NEAR(b.velocity().z, (120.0 / 10 - 9.81) * 0.02, 1e-12);
}

TEST(RigidBody, HingedBodyKeepsItsHinge) {
  BodySpec s = box(BodyFreedom::roll);
  s.hinge = Vec2{0.25, 0.3};  // off the centre of mass: the weight turns it
  s.initial_angle = 10 * std::numbers::pi / 180;
  RigidBody b = make(s, {0, -9.81});
  const Vec2 hinge = *s.hinge;
  const Vec2 r0 = b.initial_particles().front();
  const double arm = norm(r0 - hinge);
  for (int k = 0; k < 200; ++k) step(b, 1e-3, {40.0, 70.0}, 2.0);
  EXPECT_EQ(b.reference_point().x, hinge.x);
  EXPECT_EQ(b.reference_point().z, hinge.z);
  EXPECT_NEAR(norm(b.position_of(r0) - hinge), arm, 1e-12);  // rigid about the hinge
  EXPECT_GT(std::abs(b.angle() - s.initial_angle), 1e-3);    // and it did turn
  // The velocity of a particle is Omega x r about the hinge (6.6).
  const Vec2 r = b.position_of(r0) - hinge, v = b.velocity_of(r0);
  EXPECT_NEAR(dot(r, v), 0, 1e-12);
}

TEST(RigidBody, LinearDamperAbsorbsBVSquared) {
  BodySpec s = box(BodyFreedom::heave);
  s.pto.damping = 240;
  RigidBody b = make(s, {0, 0});
  step(b, 1e-3, {0, 500.0}, 0);
  const double w = b.velocity().z;
  b.set_fluid_load({0, 0}, 0);
  EXPECT_DOUBLE_EQ(b.pto_force(), -240 * w);
  EXPECT_DOUBLE_EQ(b.pto_power(), 240 * w * w);  // (6.10)
}

}  // namespace
}  // namespace wecopt
