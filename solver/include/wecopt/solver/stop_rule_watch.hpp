#pragma once
// Decides, during a run, whether the case's stop_when rule holds: the named
// figure's standard error over its value is small enough and rests on
// enough periods. It reads the monitors' figures (the same numbers
// summary.json gets), once per period of the figure, not every sample.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/solver/case.hpp"
#include "wecopt/solver/monitor.hpp"

namespace wecopt {

// The rule on one reading of its figure: at least min_periods periods and
// se <= relative_se |value|. The run's watch and `wecopt analyze
// --stop-when`'s replay both ask this.
bool stop_rule_holds(const StopRule& rule, double value, double se, int periods);

class StopRuleWatch {
 public:
  explicit StopRuleWatch(StopRule rule) : rule_(std::move(rule)) {}
  // Called after the monitors sampled at time t; true once the rule holds.
  bool holds(double t, const std::vector<std::shared_ptr<Monitor>>& monitors);
  // For summary.json: the rule, and the figure as last checked.
  nlohmann::json report() const;
  bool figure_found() const { return !monitor_.empty(); }
  const StopRule& rule() const { return rule_; }

 private:
  StopRule rule_;
  double next_check_ = 0;
  std::string monitor_;  // where the figure was found
  double value_ = 0, se_ = 0, checked_at_ = -1;
  int periods_ = 0;
};

}  // namespace wecopt
