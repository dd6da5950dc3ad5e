#include "wecopt/solver/stop_rule_watch.hpp"

#include <cmath>

namespace wecopt {

namespace {

// The period the figure's statistics step by: a device window's, a body's
// wave; 1 s of simulated time where a monitor names none.
double period_of(const nlohmann::json& figures) {
  for (const char* group : {"window", "wave"})
    if (figures.contains(group) && figures[group].is_object() && figures[group].contains("period") &&
        figures[group]["period"].is_number())
      return figures[group]["period"].get<double>();
  return 1.0;
}

double number_or_nan(const nlohmann::json& j, const std::string& key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

}  // namespace

bool stop_rule_holds(const StopRule& rule, double value, double se, int periods) {
  return periods >= rule.min_periods && std::isfinite(se) && std::isfinite(value) && value != 0 &&
         se <= rule.relative_se * std::abs(value);
}

bool StopRuleWatch::holds(double t, const std::vector<std::shared_ptr<Monitor>>& monitors) {
  if (t + 1e-9 < next_check_) return false;
  const auto dot = rule_.figure.find('.');
  const std::string wanted_monitor = dot == std::string::npos ? "" : rule_.figure.substr(0, dot);
  const std::string key = dot == std::string::npos ? rule_.figure : rule_.figure.substr(dot + 1);
  for (const auto& m : monitors) {
    if (!wanted_monitor.empty() && m->name() != wanted_monitor) continue;
    if (!monitor_.empty() && m->name() != monitor_) continue;
    const nlohmann::json f = m->figures();
    if (!f.is_object() || !f.contains(key)) continue;
    monitor_ = m->name();
    const double period = period_of(f);
    // The next period's end: checks fall on whole periods of the window.
    const double start = f.contains("window") && f["window"].contains("start") && f["window"]["start"].is_number()
                             ? f["window"]["start"].get<double>()
                             : 0.0;
    next_check_ = t < start ? start + period : start + (std::floor((t - start) / period + 1e-9) + 1) * period;
    value_ = number_or_nan(f, key);
    se_ = number_or_nan(f, key + "_se");
    periods_ = static_cast<int>(std::isfinite(number_or_nan(f, key + "_periods")) ? f[key + "_periods"].get<double>()
                                                                                  : 0);
    checked_at_ = t;
    return stop_rule_holds(rule_, value_, se_, periods_);
  }
  next_check_ = t + 1.0;  // no monitor reports it yet (a body's first samples)
  return false;
}

nlohmann::json StopRuleWatch::report() const {
  auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j = {{"figure", rule_.figure},
                      {"relative_se", rule_.relative_se},
                      {"min_periods", rule_.min_periods},
                      {"monitor", monitor_.empty() ? nlohmann::json(nullptr) : nlohmann::json(monitor_)}};
  if (checked_at_ >= 0)
    j["last_check"] = {{"time", checked_at_}, {"value", finite(value_)}, {"se", finite(se_)}, {"periods", periods_}};
  return j;
}

}  // namespace wecopt
