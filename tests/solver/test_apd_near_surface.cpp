// APD (2.13) as printed swells a still tank: a particle a few rows below
// the free surface sees a kernel cut off above it, so its shift points out
// of the water, and the surface rises while the densities stay as they
// were. numerics.apd_near_surface "tangential" keeps only the shift along
// the surface there (Lind et al. 2012) and the tank keeps its volume.
//
// Case: 1.0 m x 0.4 m of still water, dx = 0.02, 3 s, Stormer-Verlet (so
// the predictor-corrector's own noise burst is not in the way). Measured
// first (2026-12-17, one run each, before the test was written): thesis APD
// centre of mass +1.75 mm and packing -2.2 %; "tangential" -0.45 mm and
// -0.16 %. Bands from what swelling means here: 1 mm of centre of mass is
// 0.5 % of the 0.4 m column's height (the column's mean z is 0.2 m), 0.5 %
// of packing is a third of the printed APD's loss. The thesis' scheme must
// lie outside both bands, the option inside them.
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

using namespace wecopt;

namespace {
nlohmann::json still_tank_volume(const std::string& apd_near_surface) {
  auto j = still_tank_json(0.02, 1.0, 0.4, 3.0);
  j["sample_interval"] = 0.05;
  j["numerics"] = {{"time_integration", "verlet"}, {"apd_near_surface", apd_near_surface}};
  const auto summary = run_in_scratch_folder(j, "apd_" + apd_near_surface);
  EXPECT_EQ(summary["apd_near_surface"], apd_near_surface);
  return summary["figures"]["fluid_energy"];
}
}  // namespace

TEST(ApdNearSurface, TangentialShiftKeepsAStillTanksVolumeWhereThePrintedOneSwellsIt) {
  const auto thesis = still_tank_volume("thesis");
  const auto tangential = still_tank_volume("tangential");
  const double thesis_rise = thesis["centre_of_mass_rise"], tangential_rise = tangential["centre_of_mass_rise"];
  const double thesis_packing = thesis["packing_change"], tangential_packing = tangential["packing_change"];
  std::printf("still tank, 3 s, Verlet: printed APD centre of mass %+.3g mm, packing %+.3g %%; "
              "tangential %+.3g mm, %+.3g %%\n",
              1e3 * thesis_rise, 100 * thesis_packing, 1e3 * tangential_rise, 100 * tangential_packing);
  EXPECT_GT(thesis_rise, 1e-3);
  EXPECT_LT(thesis_packing, -0.005);
  EXPECT_LT(std::abs(tangential_rise), 1e-3);
  EXPECT_LT(std::abs(tangential_packing), 0.005);
}
