// The two c0 rules and the run-time density guard (issue 10).
// Expected, by hand: a 0.4 m column gives sqrt(g d) = 1.981 m/s; the
// thesis' rule with a wave of c_g = 0.9 m/s gives 25 x 0.9 = 22.5 m/s; the
// flow-speed rule gives 10 max(U, sqrt(g d)).
#include <unistd.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "test_helpers.hpp"
#include "wecopt/solver/error.hpp"
#include "wecopt/solver/run.hpp"

using namespace wecopt;

namespace {

Case still_tank_with(const nlohmann::json& numerics) {
  auto j = still_tank_json(0.02, 0.8, 0.4, 0.05);
  j["numerics"] = numerics;
  return parse_case(j);
}

TEST(SpeedOfSound, GroupVelocityRuleIsTheThesisDefault) {
  Case c = still_tank_with(nlohmann::json::object());
  EXPECT_EQ(c.numerics.c0_rule, "group_velocity");
  EXPECT_NEAR(speed_of_sound(c), 10 * std::sqrt(9.81 * 0.4), 1e-9);  // no waves: 10 sqrt(g d)
  c.max_group_velocity = 0.9;
  EXPECT_NEAR(speed_of_sound(c), 22.5, 1e-12);
}

TEST(SpeedOfSound, FlowSpeedRuleTakesTheLargerOfFlowAndHydrostaticSpeed) {
  Case c = still_tank_with({{"c0_rule", "flow_speed"}});
  c.max_group_velocity = 0.9;
  c.max_orbital_speed = 0.3;  // slower than sqrt(g d): the still water's compression decides
  EXPECT_NEAR(speed_of_sound(c), 10 * std::sqrt(9.81 * 0.4), 1e-9);
  c.max_orbital_speed = 2.5;
  EXPECT_NEAR(speed_of_sound(c), 25.0, 1e-12);
  Case given = still_tank_with({{"c0_rule", "flow_speed"}, {"max_flow_speed", 3.0}});
  EXPECT_NEAR(speed_of_sound(given), 30.0, 1e-12);
  Case fixed = still_tank_with({{"c0_rule", "flow_speed"}, {"c0", 7.0}});
  EXPECT_NEAR(speed_of_sound(fixed), 7.0, 1e-12);  // an explicit c0 wins
}

TEST(SpeedOfSound, UnknownRuleAndGuardAreRefusedByName) {
  try {
    still_tank_with({{"c0_rule", "fast"}, {"density_guard", "maybe"}});
    FAIL() << "accepted a bad c0_rule";
  } catch (const CaseError& e) {
    std::string all;
    for (const auto& f : e.errors()) all += f.field + ": " + f.message + "\n";
    EXPECT_NE(all.find("/numerics/c0_rule"), std::string::npos) << all;
    EXPECT_NE(all.find("/numerics/density_guard"), std::string::npos) << all;
  }
}

// c0 = 11.4 m/s in 0.4 m of water: the hydrostatic compression alone is
// g d / c0^2 = 3 %, over the 1 % guard and under the 10 % instability limit.
RunOptions short_run(const std::string& name) {
  RunOptions o;
  o.out_dir = (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(o.out_dir);
  o.checkpoint_interval = 0;
  o.max_steps = 20;
  return o;
}

TEST(DensityGuard, WarnsOnceAndRecordsTheExcessInTheSummary) {
  RunOptions o = short_run("wecopt_density_guard_warn");
  std::vector<std::string> warnings;
  o.on_warning = [&](const std::string& w) { warnings.push_back(w); };
  const auto summary = run_case(still_tank_with({{"c0", 11.4}}), o);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("c0 = 11.4"), std::string::npos) << warnings[0];
  const auto& g = summary["density_guard"];
  EXPECT_TRUE(g["exceeded"].get<bool>());
  EXPECT_GT(g["peak_deviation"].get<double>(), 0.02);
  EXPECT_LT(g["peak_deviation"].get<double>(), 0.05);
  EXPECT_EQ(summary["status"], "stopped");  // ran its 20 steps: a warning stops nothing
}

TEST(DensityGuard, StopModeEndsTheRunNamingTheLimit) {
  RunOptions o = short_run("wecopt_density_guard_stop");
  try {
    run_case(still_tank_with({{"c0", 11.4}, {"density_guard", "stop"}}), o);
    FAIL() << "the run went on past the guard";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("density_guard_limit"), std::string::npos) << e.what();
  }
}

TEST(DensityGuard, AdequateC0StaysUnderTheLimit) {
  RunOptions o = short_run("wecopt_density_guard_quiet");
  int warnings = 0;
  o.on_warning = [&](const std::string&) { ++warnings; };
  // g d / c0^2 = 0.44 %; 10 sqrt(g d) itself would sit at the limit by design.
  const auto summary = run_case(still_tank_with({{"c0", 30.0}}), o);
  EXPECT_EQ(warnings, 0);
  EXPECT_FALSE(summary["density_guard"]["exceeded"].get<bool>());
  EXPECT_LT(summary["density_guard"]["peak_deviation"].get<double>(), 0.01);
}

}  // namespace
