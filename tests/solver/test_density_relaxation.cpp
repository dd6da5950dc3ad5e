// numerics.density_relaxation_time (density_relaxation.cpp): where a
// particle's kernel is complete its density relaxes toward rho V at t = 0
// over its kernel-sum volume, so the corrected continuity (2.9) cannot let
// the water pack closer, or spread wider, than its pressure sees.
//
// Case: the still tank of docs/solver.md (1.0 m x 0.4 m, dx = 0.02, 3 s)
// under the thesis' scheme, whose printed APD (carried densities) swells
// it: +1.39 mm of centre of mass and -2.9 % of packing by 3 s. Bands, fixed
// before the run from the first 6 s measurement (2026-12-21, tau 0.2 s:
// +0.54 mm at 3 s): the relaxation takes at least half of the rise away.
// Numerics B (corrected continuity, follows_shift, delta-SPH 0.1) in the
// same tank: -0.30 mm at 3 s without, -0.08 mm with; too small to band.
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"
#include "wecopt/solver/error.hpp"

using namespace wecopt;

TEST(DensityRelaxation, TakesAtLeastHalfOfThePrintedApdsSwellingOutOfAStillTank) {
  const auto printed = still_tank_volume_run(nlohmann::json::object(), "relaxation_off");
  const auto relaxed = still_tank_volume_run({{"density_relaxation_time", 0.2}}, "relaxation_on");
  const double off = printed["figures"]["fluid_energy"]["centre_of_mass_rise"];
  const double on = relaxed["figures"]["fluid_energy"]["centre_of_mass_rise"];
  std::printf("still tank, 3 s, centre of mass: %+.3g mm as printed, %+.3g mm relaxing over 0.2 s\n", 1e3 * off,
              1e3 * on);
  EXPECT_GT(off, 1e-3);
  EXPECT_LT(std::abs(on), 0.5 * off);
}

TEST(DensityRelaxation, IsReadOnlyWhereGivenAndRefusesANegativeTime) {
  auto j = still_tank_json(0.05, 0.5, 0.2, 0.01);
  const Case without = parse_case(j);
  EXPECT_EQ(without.numerics.density_relaxation_time, 0);
  EXPECT_FALSE(without.canonical["numerics"].contains("density_relaxation_time"));
  j["numerics"]["density_relaxation_time"] = 1.0;
  EXPECT_EQ(parse_case(j).numerics.density_relaxation_time, 1.0);
  j["numerics"]["density_relaxation_time"] = -1.0;
  try {
    parse_case(j);
    FAIL() << "a negative density_relaxation_time was accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("density_relaxation_time"), std::string::npos) << e.what();
  }
}
