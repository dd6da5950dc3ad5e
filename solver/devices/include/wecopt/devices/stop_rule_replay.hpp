#pragma once
// A stop_when rule replayed on a finished run (`wecopt analyze DIR
// --stop-when RULE`; the table is printed by cli/stop_when_replay.cpp): the device figure after each whole period of its
// window, recomputed from the run's records by the same figure code the
// solver checks, the first period after which the rule holds, and what
// stopping there would have saved and cost against the full run. So a
// pilot run says which rule a study can afford before the study runs.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/solver/case.hpp"

namespace wecopt::devices {

struct StopReplayCheck {
  double time = 0;  // the window's start plus k whole periods
  double value = 0, se = 0;
  int periods = 0;
  bool holds = false;
};

struct StopReplay {
  StopRule rule;
  std::string monitor;  // the device monitor or the body that reports the figure
  std::vector<StopReplayCheck> checks;
  std::optional<std::size_t> stop;  // the first check that holds
  double simulated_time = 0, wall_seconds = 0;  // of the full run
  double full_value = 0, full_se = 0;
  int full_periods = 0;
};

// A device's figure is recomputed with its window cut at each whole period;
// a body's from its record cut at its analysis' from_time plus each whole
// wave period (a body's figures count their periods back from the record's
// end). Throws std::runtime_error when no device or body of the run
// reports the figure, or it has no wave period to check at.
StopReplay replay_stop_rule(const std::string& dir, const StopRule& rule);

nlohmann::json replay_json(const StopReplay& r);

}  // namespace wecopt::devices
