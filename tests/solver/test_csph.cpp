// CSPH (2.6)-(2.8): the corrected gradient of a linear field is exact, in
// the bulk and next to a wall; elsewhere the fallback B = I applies.
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"
#include "wecopt/solver/simulation.hpp"

using namespace wecopt;

TEST(Csph, LinearFieldGradientIsExactInBulkAndNearWall) {
  const double dx = 0.02;
  Simulation sim(parse_case(still_tank_json(dx, 0.6, 0.3, 0.1)));
  const auto& p = sim.particles();
  const auto& nb = sim.neighbours();
  const auto& k = sim.kernel();
  const double ax = 2.0, az = -3.0;
  auto f = [&](std::size_t j) { return ax * p.x[j] + az * p.z[j] + 1.0; };
  int corrected_bulk = 0, corrected_wall = 0, fallback = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    const bool identity = p.b11[i] == 1 && p.b12[i] == 0 && p.b21[i] == 0 && p.b22[i] == 1;
    if (identity) {
      ++fallback;
      // Only where the support is cut by the free surface.
      EXPECT_GT(p.z[i], 0.3 - 3 * k.h()) << "fallback away from the free surface at z = " << p.z[i];
      continue;
    }
    double gx = 0, gz = 0;
    for (std::uint32_t a = 0; a < nb.count(i); ++a) {
      const std::uint32_t j = nb.list(i)[a];
      const double dxij = p.x[i] - p.x[j], dzij = p.z[i] - p.z[j], r = std::hypot(dxij, dzij);
      if (r >= k.support() || r == 0) continue;
      const double d = k.derivative(r) / r;
      const double cx = (p.b11[i] * dxij + p.b12[i] * dzij) * d, cz = (p.b21[i] * dxij + p.b22[i] * dzij) * d;
      gx += p.vol[j] * (f(j) - f(i)) * cx;
      gz += p.vol[j] * (f(j) - f(i)) * cz;
    }
    EXPECT_NEAR(gx, ax, 1e-9) << "at (" << p.x[i] << ", " << p.z[i] << ")";
    EXPECT_NEAR(gz, az, 1e-9) << "at (" << p.x[i] << ", " << p.z[i] << ")";
    (p.z[i] < 2 * dx || p.x[i] < 2 * dx ? corrected_wall : corrected_bulk)++;
  }
  EXPECT_GT(corrected_bulk, 100);
  EXPECT_GT(corrected_wall, 20);
  // In a still tank even the surface row keeps an invertible alpha.
  std::printf("corrected: %d bulk, %d next to a wall; fallback: %d\n", corrected_bulk, corrected_wall, fallback);
}

// A droplet of four particles has too few neighbours for alpha to be
// trusted: B = I there.
TEST(Csph, FallsBackToIdentityWithFewNeighbours) {
  auto j = still_tank_json(0.02, 0.6, 0.3, 0.1);
  j["fluid_regions"] = {{{"rectangle", {{"min", {0.2, 0.38}}, {"max", {0.245, 0.425}}}}}};
  Simulation sim(parse_case(j));
  const auto& p = sim.particles();
  int droplet = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    ++droplet;
    EXPECT_EQ(p.b11[i], 1.0);
    EXPECT_EQ(p.b12[i], 0.0);
    EXPECT_EQ(p.b22[i], 1.0);
  }
  EXPECT_EQ(droplet, 4);
}
