#include "wecopt/devices/stop_rule_replay.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "wecopt/devices/device_figures.hpp"
#include "wecopt/solver/body_figures.hpp"
#include "wecopt/solver/results_file.hpp"
#include "wecopt/solver/stop_rule_watch.hpp"

namespace wecopt::devices {

namespace {

double number_or_nan(const nlohmann::json& j, const std::string& key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

int periods_of(const nlohmann::json& f, const std::string& key) {
  const double n = number_or_nan(f, key + "_periods");
  return std::isfinite(n) ? static_cast<int>(n) : 0;
}

void add_check(StopReplay& r, double time, const nlohmann::json& figures, const std::string& key) {
  StopReplayCheck c;
  c.time = time;
  c.value = number_or_nan(figures, key);
  c.se = number_or_nan(figures, key + "_se");
  c.periods = periods_of(figures, key);
  c.holds = stop_rule_holds(r.rule, c.value, c.se, c.periods);
  if (c.holds && !r.stop) r.stop = r.checks.size();
  r.checks.push_back(c);
}

// A body's figures are over the whole periods counted back from the end of
// its record, so each check is the record cut at the window's start plus k
// periods (the run checks once a period too; its checks may fall up to a
// period from these).
void replay_body(StopReplay& r, const std::string& dir, const nlohmann::json& figures, const std::string& key) {
  const std::string results = (std::filesystem::path(dir) / "results.h5").string();
  const nlohmann::json canonical = read_case_metadata(results);
  if (canonical.is_null()) throw std::runtime_error("--stop-when: " + results + " holds no case to read the body from");
  const Case c = parse_case(canonical);
  const BodySpec* spec = nullptr;
  for (const auto& b : c.bodies)
    if (b.name == r.monitor) spec = &b;
  if (!spec) throw std::runtime_error("--stop-when: the run's case has no body \"" + r.monitor + "\"");
  if (!spec->analysis.wave_period)
    throw std::runtime_error("--stop-when: body \"" + r.monitor + "\" has no analysis.wave_period to check at");
  const auto all = read_all_series(results);
  const auto& s = all.at(r.monitor);
  const auto &t = s.at("time"), &x = s.at("x"), &z = s.at("z"), &angle = s.at("angle"), &power = s.at("pto_power");
  const double mass = figures.at("mass").get<double>(), inertia = figures.at("inertia").get<double>();
  const double period = *spec->analysis.wave_period, start = spec->analysis.from_time;
  const double last = t.empty() ? 0 : t.back();
  for (int k = 1; start + k * period <= last + 1e-9; ++k) {
    const double until = start + k * period;
    BodyRecord rec;
    for (std::size_t i = 0; i < t.size() && t[i] <= until + 1e-9; ++i) {
      rec.time.push_back(t[i]), rec.x.push_back(x[i]), rec.z.push_back(z[i]);
      rec.angle.push_back(angle[i]), rec.pto_power.push_back(power[i]);
    }
    add_check(r, until, body_figures(*spec, rec, mass, inertia, c.fluid.rho0, -c.gravity.z), key);
  }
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
  if (r.monitor.empty()) {
    const auto& figures = summary.value("figures", nlohmann::json::object());
    for (const auto& [name, f] : figures.items())
      if ((wanted.empty() || name == wanted) && f.is_object() && f.contains("dof") && f.contains(key)) {
        r.monitor = name;
        break;
      }
    if (r.monitor.empty())
      throw std::runtime_error("--stop-when: no device or body of this run reports \"" + rule.figure + "\"");
    const auto& f = figures[r.monitor];
    r.full_value = number_or_nan(f, key), r.full_se = number_or_nan(f, key + "_se"), r.full_periods = periods_of(f, key);
    replay_body(r, dir, f, key);
    return r;
  }
  const auto& f = full[r.monitor];
  r.full_value = number_or_nan(f, key), r.full_se = number_or_nan(f, key + "_se"), r.full_periods = periods_of(f, key);
  AnalysisWindow w = window_from_inputs(f.at("inputs"));
  if (!(w.period > 0)) throw std::runtime_error("--stop-when: the " + r.monitor + " window has no wave period to check at");
  const double end = std::min(w.end, r.simulated_time);
  for (int k = 1; w.start + k * w.period <= end + 1e-9; ++k) {
    AnalysisWindow upto = w;
    upto.end = w.start + k * w.period;
    add_check(r, upto.end, device_figures(dir, upto).at(r.monitor), key);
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
