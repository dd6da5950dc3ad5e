#pragma once
// The damping zone's velocity factor (2.24); the pass is Simulation::damping_pass.
#include "wecopt/solver/case.hpp"

namespace wecopt {

// f_r(x, dt) = 1 - dt beta ((x - x0)/(x1 - x0))^2 inside the zone, 1
// outside; clamped at 0 so a long step cannot reverse a velocity.
double damping_factor(const DampingZone& zone, double x, double dt);

}  // namespace wecopt
