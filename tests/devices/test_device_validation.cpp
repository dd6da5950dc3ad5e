// Every device parameter is checked against the others; each refusal names
// the field, the allowed range and the reason.
#include <gtest/gtest.h>

#include "device_cases.hpp"

using namespace wecopt;

namespace {
// True when some error is about `field` and its message contains `words`.
bool refused(const std::vector<FieldError>& errors, const std::string& field, const std::string& words) {
  for (const auto& e : errors)
    if (e.field == field && e.message.find(words) != std::string::npos) return true;
  return false;
}
const double dx = 0.5;  // d/20
}  // namespace

TEST(OwcValidation, ThesisBaseAndChamferCasesAreAccepted) {
  for (const auto& chamfers : {nlohmann::json::object(), nlohmann::json{{"A1", 1}, {"B1", 1}},
                               nlohmann::json{{"A2", 1}, {"B2", 1}}, nlohmann::json{{"A3", 1}, {"B3", 1}},
                               nlohmann::json{{"A1", 1}, {"B1", 1}, {"A2", 1}, {"B2", 1}, {"A3", 1}, {"B3", 1}}}) {
    const auto e = device_case_errors(owc_case_json(dx, chamfers));
    EXPECT_TRUE(e.empty()) << chamfers.dump() << "\n" << format_errors(e);
  }
  const Case c = parse_device_case(owc_case_json(dx));
  ASSERT_EQ(c.walls.size(), 2u);
  EXPECT_EQ(c.walls[0].name, "paddle");
  EXPECT_EQ(c.fluid_regions.size(), 1u);
  EXPECT_EQ(c.monitors.size(), 2u);
  EXPECT_GT(c.max_group_velocity, 0.0);  // the c0 rule uses the device's wave
}

TEST(OwcValidation, DraftDeeperThanTheWaterUnderTheWall) {
  // Bed under the lip at x = 110 + 1.5: 0.4 (111.5 - 102.5) = 3.6 m; the
  // water is 10 - 3.6 = 6.4 m deep there, less 2 dx = 1 m: y <= 5.4 m.
  EXPECT_TRUE(device_case_errors(owc_case_json(dx, {{"y", 5.4}})).empty());
  const auto e = device_case_errors(owc_case_json(dx, {{"y", 5.5}}));
  EXPECT_TRUE(refused(e, "/device/y", "deeper than the water under the front wall")) << format_errors(e);
  EXPECT_TRUE(refused(e, "/device/y", "at most 5.4 m")) << format_errors(e);
}

TEST(OwcValidation, ChamferLongerThanItsWall) {
  auto e = device_case_errors(owc_case_json(dx, {{"A1", 1.5}, {"B1", 1}}));
  EXPECT_TRUE(refused(e, "/device/A1", "shorter than the lip underside (wall_thickness) = 1.5 m")) << format_errors(e);
  e = device_case_errors(owc_case_json(dx, {{"A2", 3.3}, {"B2", 1}}));
  EXPECT_TRUE(refused(e, "/device/A2", "the chamber floor (w) = 3.3 m")) << format_errors(e);
  // Back wall: bed at 0.4 (114.8 - 102.5) = 4.92 m, roof at 15 m: 10.08 m, shared by B2 and B3.
  e = device_case_errors(owc_case_json(dx, {{"A2", 1}, {"B2", 6}, {"A3", 1}, {"B3", 5}}));
  EXPECT_TRUE(refused(e, "/device/B2", "the back wall, less B3")) << format_errors(e);
  EXPECT_TRUE(refused(e, "/device/B3", "the back wall, less B2")) << format_errors(e);
  e = device_case_errors(owc_case_json(dx, {{"A3", 0}, {"B3", 1}}));
  EXPECT_TRUE(refused(e, "/device/A3", "needs both legs")) << format_errors(e);
}

TEST(OwcValidation, ChamberThatDoesNotFitBeforeTheTankEnd) {
  // Chamber face at 111.5 m; the back wall takes 4 layers = 2 m; L3 = 120: w <= 6.5 m.
  EXPECT_TRUE(device_case_errors(owc_case_json(dx, {{"w", 6.5}})).empty());
  const auto e = device_case_errors(owc_case_json(dx, {{"w", 7.0}}));
  EXPECT_TRUE(refused(e, "/device/w", "beyond the end of the tank")) << format_errors(e);
  EXPECT_TRUE(refused(e, "/device/w", "at most 6.5 m")) << format_errors(e);
}

TEST(OwcValidation, WallTooThinForTheResolutionAndOtherRanges) {
  auto e = device_case_errors(owc_case_json(dx, {{"wall_thickness", 0.9}}));
  EXPECT_TRUE(refused(e, "/device/wall_thickness", "at least 2 dx = 1 m")) << format_errors(e);
  e = device_case_errors(owc_case_json(dx, {{"toe_x", 116}}));
  EXPECT_TRUE(refused(e, "/device/toe_x", "seaward of the back wall")) << format_errors(e);
  e = device_case_errors(owc_case_json(dx, {{"w", -1}}));
  EXPECT_TRUE(refused(e, "/device/w", "allowed range")) << format_errors(e);
  e = device_case_errors(owc_case_json(dx, {{"wave", {{"H", 2.5}}}}));
  EXPECT_TRUE(refused(e, "/device/wave/T", "is required")) << format_errors(e);
  e = device_case_errors(owc_case_json(dx, {{"chamber", 3}}));
  EXPECT_TRUE(refused(e, "/device/chamber", "not a known field")) << format_errors(e);
  e = device_case_errors(owc_case_json(dx, {{"kind", "point_absorber"}}));
  EXPECT_FALSE(e.empty());
  EXPECT_EQ(e.front().field, "/device/kind");
}

TEST(OvertoppingValidation, ThesisSlopesAreAcceptedAndLimitsRefused) {
  for (double alpha : {25.0, 30.0, 45.0, 60.0})
    EXPECT_TRUE(device_case_errors(overtopping_case_json(0.82 / 60, {{"alpha", alpha}})).empty()) << alpha;
  auto e = device_case_errors(overtopping_case_json(0.82 / 60, {{"alpha", 15}}));
  EXPECT_TRUE(refused(e, "/device/alpha", "allowed range [20, 90]")) << format_errors(e);
  e = device_case_errors(overtopping_case_json(0.05, {{"crest_width", 0.05}}));
  EXPECT_TRUE(refused(e, "/device/crest_width", "at least 2 dx = 0.1 m")) << format_errors(e);
  e = device_case_errors(overtopping_case_json(0.82 / 60, {{"flume_length", 9.5}, {"alpha", 25}}));
  EXPECT_TRUE(refused(e, "/device/flume_length", "reservoir")) << format_errors(e);
  e = device_case_errors(overtopping_case_json(0.82 / 60, {{"reservoir_floor_z", 0.84}}));
  EXPECT_TRUE(refused(e, "/device/reservoir_floor_z", "below the crest")) << format_errors(e);
  e = device_case_errors(overtopping_case_json(0.82 / 60, {{"bed_slope", 0.3}}));
  EXPECT_TRUE(refused(e, "/device/bed_slope", "under water")) << format_errors(e);
}
