#pragma once
// The fluid's energy budget, recorded in every run: kinetic energy, the part
// of it that is particle-scale noise, the potential energy gained since
// t = 0 (all per metre of width), the height of the fluid's centre of mass,
// the rms speed of the noise, the mean density, and the packing: the density
// the particles' spacing gives over the one they carry, interior particles
// only (1 on an unstrained lattice). A closed tank at rest must keep them all
// at their start; a run whose noise is a large share of its kinetic energy
// is not resolving its flow (docs/solver.md, "Particle noise").
//
// The noise of particle i is its velocity variance of (2.12),
// du_i = u_i - sum_j u_j W_ij / sum_j W_ij over the fluid (self included),
// which the surface pass has already computed: for a smooth field it is of
// order h^2 times its second derivatives, so what it holds is the velocity
// that differs from particle to particle.
#include <memory>

#include "wecopt/solver/monitor.hpp"

namespace wecopt {

std::shared_ptr<Monitor> make_fluid_energy_monitor();

}  // namespace wecopt
