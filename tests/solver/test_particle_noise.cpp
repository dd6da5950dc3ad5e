// A closed tank of still water must stay still. Under the thesis' scheme it
// does not: its predictor-corrector is the explicit midpoint rule, whose
// amplification on an undamped oscillation is sqrt(1 + (omega dt)^4 / 4) per
// step, and the scheme has nothing that damps the particle-scale acoustic
// modes (nu = 1e-6 m^2/s, no artificial viscosity), so they grow until they
// saturate (docs/solver.md, "Particle noise"). The optional artificial
// viscosity is what holds the tank at rest. The fluid_energy monitor
// (recorded in every run) is what shows it.
//
// Case: 1.0 m x 0.4 m of water, dx = 0.02, 6 s. Bands, fixed after a first
// run of both (2026-12-15, the only runs before the test was written):
// alpha = 0.02 peaked at 0.021 J/m of kinetic energy and the thesis' scheme
// ended at 1.28 J/m and rising (at dx = 0.01 the same tank reached 5.6 J/m
// by 3 s). Band for alpha = 0.02: peak below 0.1 J/m, the kinetic energy
// of all 400 kg/m moving at 2.2 cm/s, about 1.3e-4 of the water's
// potential energy above the bed; the two must differ by 10x at the end.
#include <gtest/gtest.h>

#include "test_helpers.hpp"

using namespace wecopt;

namespace {
nlohmann::json still_tank_energy(double artificial_viscosity) {
  auto j = still_tank_json(0.02, 1.0, 0.4, 6.0);
  j["sample_interval"] = 0.05;
  j["numerics"] = {{"artificial_viscosity", artificial_viscosity}};
  const auto summary = run_in_scratch_folder(j, "noise_" + std::to_string(artificial_viscosity));
  EXPECT_EQ(summary["particles"]["lost"], 0);
  return summary["figures"]["fluid_energy"];
}
}  // namespace

TEST(ParticleNoise, ArtificialViscosityHoldsAStillTankAtRestWhereTheThesisSchemeGainsEnergy) {
  const auto damped = still_tank_energy(0.02);
  const auto thesis = still_tank_energy(0.0);
  std::printf("still tank, 6 s: alpha 0.02 peak KE %.4g J/m, final %.4g (noise %.4g), rise %.3g m; "
              "thesis scheme peak %.4g, final %.4g (noise %.4g), rise %.3g m\n",
              damped["peak_kinetic"].get<double>(), damped["final_kinetic"].get<double>(),
              damped["final_noise_kinetic"].get<double>(), damped["centre_of_mass_rise"].get<double>(),
              thesis["peak_kinetic"].get<double>(), thesis["final_kinetic"].get<double>(),
              thesis["final_noise_kinetic"].get<double>(), thesis["centre_of_mass_rise"].get<double>());
  EXPECT_EQ(damped["kind"], "fluid_energy");
  EXPECT_LT(damped["peak_kinetic"].get<double>(), 0.1);
  EXPECT_GT(thesis["final_kinetic"].get<double>(), 10 * damped["final_kinetic"].get<double>());
  // The noise is part of the kinetic energy, never more than all of it here.
  EXPECT_GT(thesis["final_noise_kinetic"].get<double>(), 0.0);
  EXPECT_LT(thesis["time_mean_noise_kinetic"].get<double>(), thesis["time_mean_kinetic"].get<double>());
}
