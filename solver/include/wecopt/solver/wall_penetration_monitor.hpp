#pragma once
// Fluid particles inside the fixed walls, recorded in every run: the count
// of fluid particles whose centre lies more than one particle spacing on a
// fixed wall's solid side (past the first row of wall particles; where the
// lattice cuts a slope in steps, a particle sitting in a step is less than
// a spacing deep), and when the first one got there. Four layers of wall
// particles are meant to keep every fluid particle out
// (docs/physics-notes.md, "Walls"); a run that reports any has water
// passing through a wall that is not there in the physics. Moving walls
// (paddles) and bodies are not checked.
#include <memory>

#include "wecopt/solver/monitor.hpp"

namespace wecopt {

std::shared_ptr<Monitor> make_wall_penetration_monitor();

}  // namespace wecopt
