#include "wecopt/devices/stop_rule_replay.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "wecopt/devices/device_figures.hpp"

namespace wecopt::devices {

namespace {

double number_or_nan(const nlohmann::json& j, const std::string& key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

// The rule's verdict on one reading, as StopRuleWatch gives it in the run.
bool rule_holds(const StopRule& rule, double value, double se, int periods) {
  return periods >= rule.min_periods && std::isfinite(se) && std::isfinite(value) && value != 0 &&
         se <= rule.relative_se * std::abs(value);
}

}  // namespace

StopReplay replay_stop_rule(const std::string& dir, const StopRule& rule) {
  StopReplay r;
  r.rule = rule;
  std::ifstream in(std::filesystem::path(dir) / "summary.json");
  if (!in) throw std::runtime_error("cannot open " + dir + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  r.simulated_time = summary.value("simulated_time", 0.0);
  r.wall_seconds = summary.value("wall_seconds", 0.0);
  const auto dot = rule.figure.find('.');
  const std::string wanted = dot == std::string::npos ? "" : rule.figure.substr(0, dot);
  const std::string key = dot == std::string::npos ? rule.figure : rule.figure.substr(dot + 1);
  const nlohmann::json full = device_figures(dir, std::nullopt);
  for (const auto& [name, f] : full.items())
    if ((wanted.empty() || name == wanted) && f.is_object() && f.contains(key)) {
      r.monitor = name;
      break;
    }
  if (r.monitor.empty())
    throw std::runtime_error("--stop-when: no device monitor of this run reports \"" + rule.figure +
                             "\" (the replay reads the OWC's and the overtopping ramp's figures; a body's is not replayed)");
  const auto& f = full[r.monitor];
  r.full_value = number_or_nan(f, key);
  r.full_se = number_or_nan(f, key + "_se");
  r.full_periods = static_cast<int>(std::isfinite(number_or_nan(f, key + "_periods")) ? f[key + "_periods"].get<double>() : 0);
  AnalysisWindow w = window_from_inputs(f.at("inputs"));
  if (!(w.period > 0)) throw std::runtime_error("--stop-when: the " + r.monitor + " window has no wave period to check at");
  const double end = std::min(w.end, r.simulated_time);
  for (int k = 1; w.start + k * w.period <= end + 1e-9; ++k) {
    AnalysisWindow upto = w;
    upto.end = w.start + k * w.period;
    const nlohmann::json part = device_figures(dir, upto).at(r.monitor);
    StopReplayCheck c;
    c.time = upto.end;
    c.value = number_or_nan(part, key);
    c.se = number_or_nan(part, key + "_se");
    c.periods = static_cast<int>(std::isfinite(number_or_nan(part, key + "_periods")) ? part[key + "_periods"].get<double>() : 0);
    c.holds = rule_holds(rule, c.value, c.se, c.periods);
    if (c.holds && !r.stop) r.stop = r.checks.size();
    r.checks.push_back(c);
  }
  return r;
}

nlohmann::json replay_json(const StopReplay& r) {
  auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& c : r.checks)
    checks.push_back({{"time", c.time}, {"value", finite(c.value)}, {"se", finite(c.se)}, {"periods", c.periods}, {"holds", c.holds}});
  nlohmann::json j = {{"rule", {{"figure", r.rule.figure}, {"relative_se", r.rule.relative_se}, {"min_periods", r.rule.min_periods}}},
                      {"monitor", r.monitor},
                      {"checks", checks},
                      {"full_run", {{"time", r.simulated_time}, {"value", finite(r.full_value)}, {"se", finite(r.full_se)},
                                    {"periods", r.full_periods}, {"wall_seconds", r.wall_seconds}}}};
  if (r.stop) {
    const auto& c = r.checks[*r.stop];
    const double saved = r.simulated_time > 0 ? 1 - c.time / r.simulated_time : 0;
    j["stop"] = {{"time", c.time},
                 {"value", finite(c.value)},
                 {"se", finite(c.se)},
                 {"periods", c.periods},
                 {"simulated_time_saved_fraction", saved},
                 // A step costs the same all run long, so the wall time scales with the simulated time.
                 {"wall_seconds_saved_estimate", saved * r.wall_seconds},
                 {"distance_from_full_run_in_its_se", finite(std::abs(c.value - r.full_value) / r.full_se)}};
  } else {
    j["stop"] = nullptr;
  }
  return j;
}

}  // namespace wecopt::devices
