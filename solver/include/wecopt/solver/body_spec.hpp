#pragma once
// A rigid body of a case file (thesis chapter 6): its shape, mass, degrees
// of freedom and power take-off, as read and validated from "bodies".
#include <optional>
#include <string>
#include <vector>

#include "wecopt/solver/vec2.hpp"

namespace wecopt {

class FieldReader;
struct Case;

// heave: vertical translation only (the point absorber); roll: rotation
// about a fixed hinge (roll decay, roll in waves); free: surge, heave and
// pitch about the centre of mass (the freely floating box).
enum class BodyFreedom { heave, roll, free };

// A linear damper F = -b v_z (6.10) and spring F = -k (z - z_0) on the
// heave of the centre of mass.
struct PowerTakeOff {
  double damping = 0;    // b_PTO, N s/m per metre of width
  double stiffness = 0;  // N/m per metre of width
};

// What the figures of a body need from outside the solver: the incident
// wave for (6.9)-(6.14), the metacentric height for (6.24).
struct BodyAnalysis {
  double from_time = 0;  // s: the window of the figures starts here
  std::optional<double> wave_height, wave_period, water_depth;
  std::optional<double> metacentric_height;
};

struct BodySpec {
  std::string name;
  std::vector<Vec2> polygon;         // at rest, before initial_angle
  std::optional<double> density;     // kg/m^3, or
  std::optional<double> mass;        // kg per metre of width
  std::optional<double> inertia;     // kg m^2 per metre, about the hinge (roll) or the centre of mass
  BodyFreedom dof = BodyFreedom::heave;
  std::optional<Vec2> hinge;         // roll only
  double initial_angle = 0;          // rad, counter-clockwise, about the hinge or the centre of mass
  Vec2 initial_velocity;             // m/s, of the centre of mass (heave: vertical only; not for roll)
  int shell_layers = 0;              // 0: the whole polygon is filled with particles
  PowerTakeOff pto;
  BodyAnalysis analysis;
};

// Reads one entry of the case's "bodies" array into c.bodies, and adds its
// monitor to c.monitors.
void read_body(FieldReader& r, std::size_t index, Case& c);
// Checks that need the whole case (the tank, the domain, the walls).
void check_bodies(FieldReader& r, const Case& c);

}  // namespace wecopt
