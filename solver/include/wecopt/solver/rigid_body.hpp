#pragma once
// The rigid-body constraint of thesis (6.4)-(6.8), read as the physics
// notes give it (the impulse form): after the fluid-like update of its
// particles, the body's momentum change dP = sum m_j du_j and
// dL = sum m_j r_js x du_j give U += dP / M and Omega += dL / I, and every
// particle then moves rigidly, u_j = U + Omega x r_js (6.6).
//
// Here sum m_j du_j over a step is (F + M g + F_PTO) dt, with F the
// hydrodynamic force the fluid exerts on the body's particles (see
// Simulation::body_force_pass), so the body's state is integrated with the
// same predictor-corrector as the fluid: a half step with the loads at n,
// then the full step with the loads at n + 1/2.
#include <iosfwd>
#include <vector>

#include "wecopt/solver/body_spec.hpp"

namespace wecopt {

// Lattice points ((i + 1/2) dx, (k + 1/2) dx) of a body polygon, the same
// lattice as walls and fluid: within `layers` spacings of its surface, or
// all of them (layers = 0).
std::vector<Vec2> body_lattice(const std::vector<Vec2>& polygon, int layers, real dx);

class RigidBody {
 public:
  // `filled`: lattice points of the whole polygon at rest (mass
  // properties); `made`: the points that become particles (all of them, or
  // a shell). Both before the initial rotation.
  RigidBody(BodySpec spec, const std::vector<Vec2>& filled, std::vector<Vec2> made, Vec2 gravity);

  const BodySpec& spec() const { return spec_; }
  // Particle positions at t = 0, the initial rotation applied.
  const std::vector<Vec2>& initial_particles() const { return initial_; }
  // The polygon where the body is at t = 0 (fluid is kept out of it).
  std::vector<Vec2> initial_polygon() const;

  // Rigid kinematics of the particle that was at r0 at t = 0.
  Vec2 position_of(Vec2 r0) const;
  Vec2 velocity_of(Vec2 r0) const;
  Vec2 acceleration_of(Vec2 r0) const;

  // Loads from the fluid at the current state: the force on the body and
  // its moment about the origin, sum r_j x F_j. Sets the rates.
  void set_fluid_load(Vec2 force, double moment_about_origin);
  void predict(double half_dt);  // state n -> n + 1/2 with the rates at n
  void correct(double dt);       // state n -> n + 1 with the rates at n + 1/2

  double mass() const { return mass_; }
  double inertia() const { return inertia_; }  // about the reference point
  // The hinge for roll, else the centre of mass.
  Vec2 reference_point() const { return ref_; }
  Vec2 centre_of_mass() const;
  double angle() const { return theta_; }  // rad, counter-clockwise, initial_angle included
  Vec2 velocity() const;                   // of the centre of mass
  double angular_velocity() const { return omega_; }
  Vec2 fluid_force() const { return fluid_force_; }
  double fluid_moment() const { return fluid_moment_; }  // about the reference point
  double pto_force() const;                              // vertical, on the body
  double pto_power() const;                              // b_PTO v_z^2 (6.10)
  std::size_t particle_count() const { return initial_.size(); }
  // Momentum of the body, M times the velocity of its centre of mass.
  Vec2 momentum() const { return velocity() * mass_; }

  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  void update_rates();
  Vec2 offset_at_rest(Vec2 r0) const { return r0 - ref0_; }

  BodySpec spec_;
  Vec2 gravity_;
  double mass_ = 0, inertia_ = 0;
  std::vector<Vec2> initial_;
  Vec2 ref0_, com0_;                 // reference point and centre of mass at t = 0
  double theta0_ = 0;
  // State, its start-of-step copy, and its rates.
  Vec2 ref_, ref_n_, vel_, vel_n_;   // reference point and its velocity
  double theta_ = 0, theta_n_ = 0, omega_ = 0, omega_n_ = 0;
  Vec2 accel_;
  double alpha_ = 0;
  Vec2 fluid_force_;
  double fluid_moment_ = 0;
};

}  // namespace wecopt
