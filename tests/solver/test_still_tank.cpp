// A still tank holds hydrostatic pressure: issue 2's acceptance test.
// Expected: p_bottom = rho0 g d (hydrostatics), within 3 % after the
// initial transient; no particle leaves. The thesis' scheme (nu = 1e-6, no
// artificial dissipation) keeps spurious velocities small but does not
// damp them: its test bounds them (rms below 2.5 % of sqrt(g d)). With the
// optional artificial viscosity the kinetic energy must decay.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_helpers.hpp"
#include "wecopt/solver/simulation.hpp"

using namespace wecopt;

namespace {
struct StillTankRun {
  double p_bottom, expected, ke_peak, ke_late_max, v_rms_late;
  std::size_t lost;
};

StillTankRun run_still_tank(double artificial_viscosity) {
  const double dx = 0.02, depth = 0.4, length = 0.8;
  auto j = still_tank_json(dx, length, depth, 1.5);
  j["numerics"] = {{"artificial_viscosity", artificial_viscosity}};
  Simulation sim(parse_case(j));
  const double rho0 = 1000, g = 9.81;
  double ke_peak = 0, ke_late_max = 0;
  double p_sum = 0;
  int p_samples = 0;
  while (sim.time() < 1.5) {
    sim.advance();
    const double ke = sim.kinetic_energy();
    ke_peak = std::max(ke_peak, ke);
    if (sim.time() > 1.25) {
      ke_late_max = std::max(ke_late_max, ke);
      // Pressure at the bottom: interpolated at the first fluid row, then
      // extrapolated hydrostatically the half spacing to z = 0.
      const auto s = sim.sample_point({length / 2, 0.5 * dx});
      p_sum += s.pressure + rho0 * g * 0.5 * dx;
      ++p_samples;
    }
  }
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {  // every fluid particle stays inside the tank
    if (p.kind[i] != ParticleKind::fluid) continue;
    EXPECT_GT(p.x[i], 0.0);
    EXPECT_LT(p.x[i], length);
    EXPECT_GT(p.z[i], 0.0);
  }
  const double mass = sim.fluid_count() * sim.case_spec().particle_mass();
  StillTankRun r{p_sum / std::max(p_samples, 1), rho0 * g * depth, ke_peak, ke_late_max,
                 std::sqrt(2 * ke_late_max / mass), sim.lost_count()};
  std::printf("alpha %.2f: bottom pressure %.1f Pa, hydrostatic %.1f Pa (%.2f %%); KE peak %.3g J/m, "
              "late max %.3g J/m, late rms speed %.3g m/s; max |rho / rho0 - 1| %.3g at the end\n",
              artificial_viscosity, r.p_bottom, r.expected, 100 * (r.p_bottom / r.expected - 1), ke_peak,
              ke_late_max, r.v_rms_late, sim.density_deviation());
  return r;
}
}  // namespace

TEST(StillTank, ThesisSchemeHoldsHydrostaticPressure) {
  const auto r = run_still_tank(0.0);
  EXPECT_NEAR(r.p_bottom / r.expected, 1.0, 0.03);
  EXPECT_EQ(r.lost, 0u);
  EXPECT_LT(r.v_rms_late, 0.025 * std::sqrt(9.81 * 0.4));
}

TEST(StillTank, WithArtificialViscosityKineticEnergyDecays) {
  const auto r = run_still_tank(0.05);
  EXPECT_NEAR(r.p_bottom / r.expected, 1.0, 0.03);
  EXPECT_EQ(r.lost, 0u);
  EXPECT_LT(r.ke_late_max, 0.5 * r.ke_peak);
}
