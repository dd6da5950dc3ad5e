// The point absorber as a study device: a design becomes the section 6.2.2
// case the solver accepts, with the buoy at its equilibrium draft and the
// design's PTO damping, and a study the tank cannot hold is refused naming
// the field and its allowed range.
#include <gtest/gtest.h>

#include "wecopt/optimizer/study_error.hpp"
#include "wecopt/server/device_builder.hpp"
#include "wecopt/server/study_engine.hpp"
#include "wecopt/solver/case.hpp"

namespace wecopt::server {
namespace {

nlohmann::json point_absorber_study(double dx_fraction) {
  return {{"name", "b_PTO"},
          {"device", "point_absorber"},
          {"fixed", {{"depth", 1.1}, {"end_time", 20}, {"analysis_start", 8}}},
          {"sea_states", {{{"kind", "regular"}, {"H", 0.16}, {"T", 1.5}, {"weight", 1}}}},
          {"variables", {{{"name", "b_PTO"}, {"levels", {0, 240}}}}},
          {"objective", {{"figure", "mean_power"}, {"sense", "maximise"}}},
          {"resolution", {{"dx", dx_fraction}}},
          {"method", {{"kind", "grid"}}}};
}

std::vector<opt::FieldError> errors_of(const nlohmann::json& j) {
  try {
    validate_study(j, 100);
  } catch (const opt::StudyError& e) {
    return e.errors();
  }
  return {};
}

std::string message_of(const std::vector<opt::FieldError>& errors, const std::string& field) {
  for (const auto& e : errors)
    if (e.field == field) return e.message;
  return "";
}

}  // namespace

TEST(PointAbsorberStudy, ADesignIsTheSection622CaseWithItsDamping) {
  const auto device = find_device_builder("point_absorber");
  ASSERT_TRUE(device);
  const nlohmann::json sea = {{"kind", "regular"}, {"H", 0.16}, {"T", 1.5}};
  const auto j = device->build_case({{"depth", 1.1}}, {{"b_PTO", 240.0}}, sea, 0.014 / 1.1);
  const Case c = parse_case(j);
  ASSERT_EQ(c.bodies.size(), 1u);
  const BodySpec& buoy = c.bodies[0];
  EXPECT_DOUBLE_EQ(buoy.pto.damping, 240.0);
  EXPECT_EQ(buoy.dof, BodyFreedom::heave);
  // Density 500 floats the 0.22 m box half submerged: its centre on the still water.
  EXPECT_NEAR(j["bodies"][0]["rectangle"]["min"][1].get<double>(), 1.1 - 0.11, 1e-12);
  EXPECT_NEAR(j["bodies"][0]["rectangle"]["max"][1].get<double>(), 1.1 + 0.11, 1e-12);
  EXPECT_NEAR(c.dx, 0.014, 1e-12);
  EXPECT_EQ(j["name"], "point_absorber b_PTO=240 H=0.16 T=1.5 dx=0.014");
  // A design snapped to a lattice reads as written, not to the last binary digit.
  EXPECT_EQ(device->build_case({{"depth", 1.1}}, {{"b_PTO", 0.1 * 27}}, sea, 0.0127)["name"],
            "point_absorber b_PTO=2.7 H=0.16 T=1.5 dx=0.01397");
  EXPECT_EQ(j["waves"]["regular"]["height"], 0.16);
  EXPECT_TRUE(errors_of(point_absorber_study(0.014 / 1.1)).empty());
}

TEST(PointAbsorberStudy, ResolutionTooCoarseForTheBuoyIsRefusedWithTheLargestDx) {
  const auto m = message_of(errors_of(point_absorber_study(0.06)), "/resolution/dx");
  EXPECT_NE(m.find("dx <= 0.055 m"), std::string::npos) << m;
}

TEST(PointAbsorberStudy, BuoyOffTheFlatBedOrTooHeavyIsRefused) {
  auto j = point_absorber_study(0.0127);
  j["fixed"]["buoy_x"] = 4.7;
  EXPECT_NE(message_of(errors_of(j), "/fixed/buoy_x").find("[1.35, 4.5] m"), std::string::npos);
  j = point_absorber_study(0.0127);
  j["fixed"]["density"] = 990;
  j["fixed"]["height"] = 1.2;
  j["fixed"]["wall_height"] = 3.0;
  EXPECT_NE(message_of(errors_of(j), "/fixed/depth").find("keel"), std::string::npos);
  j = point_absorber_study(0.0127);
  j["fixed"]["analysis_start"] = 25;
  EXPECT_NE(message_of(errors_of(j), "/fixed/analysis_start").find("before end_time"), std::string::npos);
}

}  // namespace wecopt::server
