// A bad case is refused with every bad field named, its value and range.
#include <gtest/gtest.h>

#include "test_helpers.hpp"
#include "wecopt/solver/error.hpp"

using namespace wecopt;

namespace {
std::vector<FieldError> errors_of(const nlohmann::json& j) {
  try {
    parse_case(j);
  } catch (const CaseError& e) {
    return e.errors();
  }
  return {};
}
bool names(const std::vector<FieldError>& errors, const std::string& field, const std::string& fragment = "") {
  for (const auto& e : errors)
    if (e.field == field && e.message.find(fragment) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(CaseValidation, AcceptsAGoodCaseAndFillsDefaults) {
  const Case c = parse_case(still_tank_json(0.02, 1, 0.4, 1));
  EXPECT_DOUBLE_EQ(c.numerics.cfl, 0.4);
  EXPECT_EQ(c.canonical["numerics"]["cfl"], 0.4);
  EXPECT_EQ(c.canonical["fluid"]["rho0"], 1000.0);
  EXPECT_EQ(c.walls.size(), 1u);
}

TEST(CaseValidation, NamesEachBadField) {
  auto j = still_tank_json(0.02, 1, 0.4, 1);
  j["dx"] = -1;
  j["numerics"] = {{"cfl", 3.0}, {"smoothing", 2}};
  j["colour"] = "blue";
  j["gauges"][0]["x"] = 7.5;
  const auto e = errors_of(j);
  EXPECT_TRUE(names(e, "/dx", "allowed range")) << format_errors(e);
  EXPECT_TRUE(names(e, "/numerics/cfl", "is 3, allowed range [0.01, 1]")) << format_errors(e);
  EXPECT_TRUE(names(e, "/numerics/smoothing", "not a known field")) << format_errors(e);
  EXPECT_TRUE(names(e, "/colour", "not a known field")) << format_errors(e);
}

TEST(CaseValidation, GaugeOutsideTank) {
  auto j = still_tank_json(0.02, 1, 0.4, 1);
  j["gauges"][1]["x"] = 7.5;
  const auto e = errors_of(j);
  EXPECT_TRUE(names(e, "/gauges/1/x", "outside the tank")) << format_errors(e);
}

TEST(CaseValidation, RequiredFieldsAndShapes) {
  const nlohmann::json j = {{"dx", 0.01}, {"end_time", 1.0}, {"walls", {{{"polyline", {{0, 0}}}}}}};
  const auto e = errors_of(j);
  EXPECT_TRUE(names(e, "/fluid_regions", "required")) << format_errors(e);
  EXPECT_TRUE(names(e, "/walls/0/polyline", "at least 2 points")) << format_errors(e);
  auto k = still_tank_json(0.02, 1, 0.4, 1);
  k["fluid_regions"][0] = {{"polygon", {{0, 0}, {1, 1}, {1, 0}, {0, 1}}}};
  EXPECT_TRUE(names(errors_of(k), "/fluid_regions/0/polygon", "cross itself"));
  auto m = still_tank_json(0.02, 1, 0.4, 1);
  m["walls"] = {{{"polyline", {{0, 0}, {1, 0}}}, {"solid_side", "below"}}};
  m.erase("tank");
  EXPECT_TRUE(names(errors_of(m), "/walls/0/solid_side", "allowed: \"right\", \"left\""));
}

TEST(CaseValidation, TooManyParticles) {
  auto j = still_tank_json(0.0001, 10, 5, 1);
  EXPECT_TRUE(names(errors_of(j), "/dx", "at most 5,000,000"));
}

TEST(CaseValidation, CanonicalHashIgnoresRoundingNoise) {
  auto a = still_tank_json(0.02, 1, 0.4, 1), b = a;
  b["dx"] = 0.0200000000001;
  EXPECT_EQ(canonical_hash(parse_case(a).canonical), canonical_hash(parse_case(b).canonical));
  b["dx"] = 0.021;
  EXPECT_NE(canonical_hash(parse_case(a).canonical), canonical_hash(parse_case(b).canonical));
}
