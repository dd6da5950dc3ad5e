#pragma once
// The table of `wecopt analyze DIR --stop-when RULE` (the replay itself:
// wecopt/devices/stop_rule_replay.hpp).
#include "wecopt/devices/stop_rule_replay.hpp"

namespace wecopt::cli {

void print_replay(const devices::StopReplay& r);

}  // namespace wecopt::cli
