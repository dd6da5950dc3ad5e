// APD (2.13), delta r_i = beta sum_j r_ij / |r_ij|^3 r0^2 |delta u_i| dt, is
// singular as r_ij -> 0. In the overtopping flume at d/60 (docs/solver.md,
// "APD's singularity") pairs that came within ~1e-3 dx of each other were
// thrown 0.04-0.4 m in one step, through the bed. numerics.apd_max_shift
// caps the shift of one step (in dx).
//
// Case: a 0.6 m x 0.4 m still tank at dx = 0.02 with a linear shear
// u = 0.5 z (so delta u_i, and with it the shift, is not zero), one
// particle of the middle moved to 1e-3 dx from its right-hand neighbour,
// one step. Expected size of the printed shift: beta 0.04, r0 ~ dx, |delta
// u| ~ 0.5 1/s x h ~ 0.013 m/s, dt ~ 5e-4 s, r = 1e-3 dx: 0.04 x 1e6 x 0.013
// x 5e-4 ~ 0.3 m, some 14 dx. So: as printed the particle must move more
// than 2 dx; with the cap 0.1 at most 0.1 dx plus what its velocity
// carries it (|u| dt < 1e-4 m) and what the pressure of the pair adds
// (the kernel's gradient vanishes at r = 0; bounded here by 0.02 dx).
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"
#include "wecopt/solver/simulation.hpp"

using namespace wecopt;

namespace {
constexpr double dx = 0.02;

struct Step {
  double moved = 0;  // of the displaced particle, m
  std::size_t capped = 0;
};

Step one_step_of_a_close_pair(double apd_max_shift) {
  auto j = still_tank_json(dx, 0.6, 0.4, 1.0);
  j["numerics"] = {{"apd_max_shift", apd_max_shift}};
  Simulation sim(parse_case(j));
  auto& p = sim.mutable_particles();
  std::size_t mover = p.size(), target = p.size();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    p.u[i] = 0.5 * p.z[i];
    if (std::abs(p.x[i] - 0.29) < 1e-9 && std::abs(p.z[i] - 0.19) < 1e-9) mover = i;
    if (std::abs(p.x[i] - 0.31) < 1e-9 && std::abs(p.z[i] - 0.19) < 1e-9) target = i;
  }
  EXPECT_LT(mover, p.size());
  EXPECT_LT(target, p.size());
  p.x[mover] = p.x[target] - 1e-3 * dx;
  p.u[mover] = p.u[target];
  const int id = p.id[mover];
  const Vec2 start{p.x[mover], p.z[mover]};
  sim.advance();
  const auto& q = sim.particles();
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.id[i] == id) return {norm(Vec2{q.x[i], q.z[i]} - start), sim.apd_shifts_capped()};
  ADD_FAILURE() << "particle " << id << " not found";
  return {};
}
}  // namespace

TEST(ApdMaxShift, AsPrintedAPairWithin1e3DxIsThrownApart) {
  const Step printed = one_step_of_a_close_pair(0.0);
  std::printf("printed (2.13): the particle moved %.4g m (%.3g dx) in one step\n", printed.moved, printed.moved / dx);
  EXPECT_GT(printed.moved, 2 * dx);
  EXPECT_EQ(printed.capped, 0u);
}

TEST(ApdMaxShift, TheCapHoldsTheShiftOfOneStepToItsFractionOfDx) {
  const Step capped = one_step_of_a_close_pair(0.1);
  std::printf("apd_max_shift 0.1: the particle moved %.4g m (%.3g dx), %zu shifts capped\n", capped.moved,
              capped.moved / dx, capped.capped);
  EXPECT_LE(capped.moved, 0.12 * dx);
  EXPECT_GE(capped.capped, 1u);
}
