// The waves section refuses what the tank cannot make, naming the field
// and the allowed value: a wave steeper than the breaking limit (Miche;
// H/lambda = 1/7 at d = lambda is 0.1429 > 0.142 tanh(2 pi) = 0.1420), too
// few particles per wave height, a gauge outside the water, a damping zone
// reaching the paddle; and parse_case refuses a paddle no waves section
// drives.
#include <gtest/gtest.h>

#include "tank_case.hpp"
#include "wecopt/solver/case.hpp"
#include "wecopt/solver/error.hpp"
#include "wecopt/solver/paddle_motion.hpp"
#include "wecopt/solver/wave_tank.hpp"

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
bool names(const std::vector<FieldError>& errors, const std::string& field, const std::string& fragment) {
  for (const auto& e : errors)
    if (e.field == field && e.message.find(fragment) != std::string::npos) return true;
  return false;
}
// Table 3.1's shape at lambda = 0.5 (d = lambda), dx = lambda / 100.
nlohmann::json deep_tank(double steepness) {
  TankShape s;
  s.dx = 0.005, s.depth = 0.5, s.toe = 1.25;
  return flap_tank_json(s, {{"regular", {{"height", steepness * 0.5}, {"wavelength", 0.5}}}});
}
}  // namespace

class WavesSection : public ::testing::Test {
 protected:
  void SetUp() override { register_wave_tank(); }
};

TEST_F(WavesSection, AcceptsTheTable31Wave) {
  EXPECT_TRUE(errors_of(deep_tank(0.1)).empty()) << format_errors(errors_of(deep_tank(0.1)));
  EXPECT_TRUE(errors_of(deep_tank(1.0 / 8)).empty());
}

TEST_F(WavesSection, RefusesABreakingWaveUnlessAskedTo) {
  for (double steepness : {1.0 / 7, 1.0 / 6}) {
    const auto e = errors_of(deep_tank(steepness));
    EXPECT_TRUE(names(e, "/waves/regular", "Miche limit")) << format_errors(e);
    EXPECT_TRUE(names(e, "/waves/regular", "\"allow_breaking\": true")) << format_errors(e);
    auto j = deep_tank(steepness);
    j["waves"]["allow_breaking"] = true;  // the thesis' 1/7 and 1/6 runs, breaking on purpose
    EXPECT_TRUE(errors_of(j).empty()) << format_errors(errors_of(j));
  }
}

TEST_F(WavesSection, RefusesTooFewParticlesPerWaveHeight) {
  auto j = deep_tank(0.1);
  j["dx"] = 0.01;  // H = 0.05 m spans 5 particles
  const auto e = errors_of(j);
  EXPECT_TRUE(names(e, "/waves/regular", "at least 8 are needed: dx must be <= 0.00625 m")) << format_errors(e);
}

TEST_F(WavesSection, RefusesAGaugeOutsideTheWater) {
  auto j = deep_tank(0.1);
  j["gauges"].push_back({{"name", "behind_beach"}, {"kind", "elevation"}, {"x", 2.6}});
  j["walls"][1]["polyline"][2] = {3.5, 0.75};  // walls reach x = 3.5, the water ends at 2.5
  const auto e = errors_of(j);
  EXPECT_TRUE(names(e, "/waves", "gauge \"behind_beach\" at x = 2.6 m is outside the tank's water")) << format_errors(e);
}

TEST_F(WavesSection, RefusesADampingZoneReachingThePaddle) {
  auto j = deep_tank(0.1);
  j["waves"]["damping_zones"] = {{{"x0", 0.0}, {"x1", 0.4}}};
  const auto e = errors_of(j);
  EXPECT_TRUE(names(e, "/waves/damping_zones/0/x0", "reaches the paddle")) << format_errors(e);
  j["waves"]["damping_zones"] = {{{"x0", 1.5}, {"x1", 2.5}}};
  EXPECT_TRUE(errors_of(j).empty());
  EXPECT_EQ(parse_case(j).damping_zones.at(0).beta, 10.0);  // the thesis' beta
}

TEST_F(WavesSection, NeedsExactlyOneWaveAndAPaddle) {
  auto j = deep_tank(0.1);
  j["waves"]["irregular"] = {{"peak_frequency", 1.0}, {"band", {0.5, 2.0}}};
  EXPECT_TRUE(names(errors_of(j), "/waves", "exactly one of \"regular\" or \"irregular\""));
  auto k = deep_tank(0.1);
  k["walls"][0].erase("motion");
  EXPECT_TRUE(names(errors_of(k), "/waves", "no wall has a \"flap\" or \"piston\" motion"));
}

TEST_F(WavesSection, RefusesAPaddleWithoutAWavesSection) {
  for (const char* type : {"flap", "piston"}) {
    auto j = deep_tank(0.1);
    j.erase("waves");
    if (std::string(type) == "piston") j["walls"][0]["motion"] = {{"type", "piston"}};
    const auto e = errors_of(j);
    EXPECT_TRUE(names(e, "/walls/0/motion/type", "only a \"waves\" section drives")) << type << format_errors(e);
  }
  auto still = deep_tank(0.1);
  still.erase("waves");
  still["walls"][0].erase("motion");
  EXPECT_TRUE(errors_of(still).empty()) << format_errors(errors_of(still));
}

TEST_F(WavesSection, RefusesABadSpectrumBand) {
  auto j = deep_tank(0.1);
  j["waves"].erase("regular");
  j["waves"]["irregular"] = {{"peak_frequency", 3.0}, {"band", {0.5, 2.0}}};
  EXPECT_TRUE(names(errors_of(j), "/waves/irregular/peak_frequency", "outside the band"));
  j["waves"]["irregular"]["band"] = {2.0, 0.5};
  EXPECT_TRUE(names(errors_of(j), "/waves/irregular/band", "0 < f_low < f_high"));
}

TEST_F(WavesSection, ABadWaveDoesNotMakeTheOtherFieldsUnknown) {
  for (bool both : {false, true}) {
    auto j = deep_tank(0.1);
    j["waves"]["regular"]["period"] = 0.6;  // both period and wavelength: the wave cannot be read
    if (both) j["waves"]["irregular"] = {{"peak_frequency", 1.0}};
    j["waves"]["allow_breaking"] = true;
    j["waves"]["damping_zones"] = {{{"x0", 1.5}, {"x1", 2.5}}};
    const auto e = errors_of(j);
    EXPECT_FALSE(e.empty());
    for (const auto& err : e) EXPECT_EQ(err.message.find("not a known field"), std::string::npos) << format_errors(e);
  }
}

TEST_F(WavesSection, ActiveAbsorptionIsTunedToTheWaveAndItsProbeKeptOffThePaddle) {
  auto j = deep_tank(0.1);
  j["waves"]["active_absorption"] = nlohmann::json::object();
  const Case c = parse_case(j);
  const auto& paddle = dynamic_cast<const PaddleMotion&>(*c.walls.at(0).motion);
  EXPECT_TRUE(paddle.absorbs());
  // A probe inside the paddle's kernel support would read a surface the wall's missing fluid lowers.
  j["waves"]["active_absorption"] = {{"probe_distance", 0.001}};
  EXPECT_TRUE(names(errors_of(j), "/waves/active_absorption/probe_distance", "allowed range")) << format_errors(errors_of(j));
  j["waves"]["active_absorption"] = {{"drift_time", 0.1}};  // under one period (0.566 s)
  EXPECT_TRUE(names(errors_of(j), "/waves/active_absorption/drift_time", "allowed range"));
  j["waves"]["active_absorption"] = {{"gain", 3}};
  EXPECT_TRUE(names(errors_of(j), "/waves/active_absorption/gain", "not a known field"));
}
