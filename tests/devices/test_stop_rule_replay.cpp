// `wecopt analyze DIR --stop-when RULE` replays a stop_when rule on a
// finished run: at each whole period of the device's window it recomputes
// the figure from the run's records and applies the solver's rule. Here on
// records made by hand (the chamber's surface speed v = a_k sin(2 pi t / T)
// with a_k cycling 1, 1.2, 1.4 by period from t = 1 s), so every check's
// value and SE are known from the per-period values.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <unistd.h>

#include "wecopt/devices/stop_rule_replay.hpp"
#include "wecopt/solver/case.hpp"
#include "wecopt/solver/results_file.hpp"
#include "wecopt/waves/period_statistics.hpp"

using namespace wecopt;
namespace fs = std::filesystem;

namespace {

constexpr double T = 2.0;

class HandMadeChamber final : public SeriesMonitor {
 public:
  HandMadeChamber() {
    series_ = {{"time", "s", {}}, {"v", "m/s", {}}, {"eta", "m", {}}, {"p_air", "Pa", {}}};
    for (int i = 0; i <= 2100; ++i) {
      const double t = 0.01 * i;
      const double a = t < 1 ? 1 : 1 + 0.2 * (static_cast<int>(std::floor((t - 1) / T + 1e-9)) % 3);
      series_[0].values.push_back(t);
      series_[1].values.push_back(a * std::sin(2 * std::numbers::pi * t / T));
      series_[2].values.push_back(0.0);
      series_[3].values.push_back(0.0);
    }
  }
  std::string name() const override { return "owc_chamber"; }
  void sample(const SimulationView&) override {}
};

// A run directory with the chamber's records over 21 s and its summary.
std::string hand_made_run() {
  const fs::path dir = fs::temp_directory_path() / ("wecopt_stop_replay_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    ResultsWriter w((dir / "results.h5").string(), false, 0);
    w.write_metadata(nlohmann::json::object(), "test");
    w.write_series({std::make_shared<HandMadeChamber>()});
  }
  const nlohmann::json inputs = {{"chamber_length", 3.0}, {"damping", 1.0}, {"air_density", 1.2},
                                 {"incident_power", 1000.0}, {"window_start", 1.0}, {"analysis_period", T}};
  std::ofstream(dir / "summary.json") << nlohmann::json{{"simulated_time", 21.0}, {"wall_seconds", 420.0},
                                                        {"figures", {{"owc_chamber", {{"inputs", inputs}}}}}}
                                             .dump();
  return dir.string();
}

double eei_of_period(int k) { return 100 * 1.2 * 3.0 * std::pow(1 + 0.2 * (k % 3), 3) * 4 / (3 * std::numbers::pi) / 1000; }

}  // namespace

TEST(StopRuleReplay, EachWholePeriodIsCheckedAsTheSolverWouldAndTheFirstThatHoldsStops) {
  const std::string dir = hand_made_run();
  // 10 whole periods in [1, 21] s. The relative SE after n periods of the
  // cycle: take the rule's threshold between its values at n = 6 and n = 7
  // so the replay must stop exactly at the 7th (t = 15 s) or later where it
  // first holds.
  std::vector<double> rel(11, NAN);
  for (int n = 3; n <= 10; ++n) {
    std::vector<double> v;
    for (int k = 0; k < n; ++k) v.push_back(eei_of_period(k));
    const auto s = waves::period_statistics(v);
    rel[n] = s.standard_error / s.mean;
  }
  StopRule rule;
  rule.figure = "EEI";
  rule.min_periods = 4;
  rule.relative_se = 0.5 * (rel[6] + rel[7]);
  const auto r = devices::replay_stop_rule(dir, rule);
  EXPECT_EQ(r.monitor, "owc_chamber");
  ASSERT_EQ(r.checks.size(), 10u);
  std::optional<int> expected_stop;
  for (int n = 1; n <= 10; ++n) {
    const auto& c = r.checks[n - 1];
    EXPECT_NEAR(c.time, 1 + n * T, 1e-12);
    EXPECT_EQ(c.periods, n);
    double mean = 0;
    for (int k = 0; k < n; ++k) mean += eei_of_period(k) / n;
    EXPECT_NEAR(c.value, mean, 0.01 * mean) << "after " << n << " periods";
    if (n >= 3) EXPECT_NEAR(c.se / c.value, rel[n], 0.05 * rel[n]) << "after " << n << " periods";
    const bool holds = n >= rule.min_periods && rel[n] <= rule.relative_se;
    EXPECT_EQ(c.holds, holds) << "after " << n << " periods";
    if (holds && !expected_stop) expected_stop = n - 1;
  }
  ASSERT_TRUE(expected_stop);
  ASSERT_TRUE(r.stop);
  EXPECT_EQ(static_cast<int>(*r.stop), *expected_stop);
  const auto j = devices::replay_json(r);
  const double saved = 1 - r.checks[*r.stop].time / 21.0;
  EXPECT_NEAR(j["stop"]["simulated_time_saved_fraction"].get<double>(), saved, 1e-12);
  EXPECT_NEAR(j["stop"]["wall_seconds_saved_estimate"].get<double>(), saved * 420.0, 1e-9);
  EXPECT_NEAR(j["stop"]["distance_from_full_run_in_its_se"].get<double>(),
              std::abs(r.checks[*r.stop].value - r.full_value) / r.full_se, 1e-12);

  rule.relative_se = 1e-6;  // never met: the run would go to its end
  EXPECT_FALSE(devices::replay_stop_rule(dir, rule).stop);
  rule.figure = "buoy.mean_power";
  EXPECT_THROW(devices::replay_stop_rule(dir, rule), std::runtime_error);
  fs::remove_all(dir);
}

namespace {

// A heaving buoy whose PTO power is 1, 2, 3 W/m in turn, one value per
// wave period of 2 s from the analysis' from_time of 1 s, over 21 s.
class HandMadeBuoy final : public SeriesMonitor {
 public:
  HandMadeBuoy() {
    series_ = {{"time", "s", {}}, {"x", "m", {}}, {"z", "m", {}}, {"angle", "rad", {}}, {"pto_power", "W/m", {}}};
    for (int i = 0; i <= 2100; ++i) {
      const double t = 0.01 * i;
      const int k = static_cast<int>(std::floor((t - 1) / T + 1e-9));
      series_[0].values.push_back(t);
      series_[1].values.push_back(1.0);
      series_[2].values.push_back(0.4 + 0.01 * std::sin(2 * std::numbers::pi * t / T));
      series_[3].values.push_back(0.0);
      series_[4].values.push_back(t < 1 ? 0.0 : 1.0 + k % 3);
    }
  }
  std::string name() const override { return "buoy"; }
  void sample(const SimulationView&) override {}
};

}  // namespace

TEST(StopRuleReplay, ABodysFigureIsReplayedOnItsRecordCutAtEachWavePeriod) {
  const nlohmann::json j = {
      {"name", "hand-made buoy"}, {"dx", 0.02}, {"end_time", 21.0},
      {"tank", {{"length", 2.0}, {"height", 1.0}}},
      {"fluid_regions", {{{"rectangle", {{"min", {0, 0}}, {"max", {2.0, 0.4}}}}}}},
      {"bodies", {{{"name", "buoy"}, {"rectangle", {{"min", {0.9, 0.35}}, {"max", {1.1, 0.45}}}}, {"density", 500},
                   {"dof", "heave"}, {"pto", {{"damping", 100}}},
                   {"analysis", {{"from_time", 1.0}, {"wave_height", 0.02}, {"wave_period", T}, {"water_depth", 0.4}}}}}}};
  const Case c = parse_case(j);
  const fs::path dir = fs::temp_directory_path() / ("wecopt_stop_replay_body_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    ResultsWriter w((dir / "results.h5").string(), false, 0);
    w.write_metadata(c.canonical, "test");
    w.write_series({std::make_shared<HandMadeBuoy>()});
  }
  ASSERT_EQ(read_case_metadata((dir / "results.h5").string()), c.canonical);
  std::ofstream(dir / "summary.json") << nlohmann::json{
      {"simulated_time", 21.0}, {"wall_seconds", 100.0},
      {"figures", {{"buoy", {{"dof", "heave"}, {"mass", 10.0}, {"inertia", 0.1}, {"mean_power", 2.0},
                             {"mean_power_se", 0.3}, {"mean_power_periods", 10}}}}}}.dump();
  StopRule rule;
  rule.figure = "buoy.mean_power";
  rule.min_periods = 3;
  rule.relative_se = 1.0;
  const auto r = devices::replay_stop_rule(dir.string(), rule);
  EXPECT_EQ(r.monitor, "buoy");
  ASSERT_EQ(r.checks.size(), 10u);
  for (int n = 1; n <= 10; ++n) {
    std::vector<double> v;
    for (int k = 0; k < n; ++k) v.push_back(1.0 + k % 3);
    const auto s = waves::period_statistics(v);
    const auto& ch = r.checks[n - 1];
    EXPECT_NEAR(ch.time, 1 + n * T, 1e-12);
    EXPECT_EQ(ch.periods, n) << "after " << n << " periods";
    EXPECT_NEAR(ch.value, s.mean, 0.01 * s.mean) << "after " << n << " periods";
    if (n >= 3) EXPECT_NEAR(ch.se, s.standard_error, 0.05 * s.standard_error) << "after " << n << " periods";
  }
  // The first check with 3 periods and an SE within the figure: 1, 2, 3 W/m have SE 0.58 on a mean of 2.
  ASSERT_TRUE(r.stop);
  EXPECT_EQ(*r.stop, 2u);
  EXPECT_DOUBLE_EQ(r.full_value, 2.0);
  fs::remove_all(dir);
}
