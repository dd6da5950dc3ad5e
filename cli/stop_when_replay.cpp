#include "stop_when_replay.hpp"

#include <cmath>
#include <cstdio>

namespace wecopt::cli {

void print_replay(const devices::StopReplay& r) {
  std::printf("\nstop_when replayed: %s, relative SE <= %g on at least %d periods (%s)\n", r.rule.figure.c_str(),
              r.rule.relative_se, r.rule.min_periods, r.monitor.c_str());
  std::printf("  %9s %12s %12s %8s %7s %s\n", "t (s)", "value", "SE", "rel. SE", "periods", "");
  for (std::size_t k = 0; k < r.checks.size(); ++k) {
    const auto& c = r.checks[k];
    std::printf("  %9.3f %12.5g %12.5g %8.3f %7d %s\n", c.time, c.value, c.se, std::abs(c.se / c.value), c.periods,
                r.stop && *r.stop == k ? "<- stops here" : "");
  }
  std::printf("  full run: %.5g +- %.3g over %d periods, %.1f s simulated, %.0f s wall\n", r.full_value, r.full_se,
              r.full_periods, r.simulated_time, r.wall_seconds);
  if (!r.stop) {
    std::printf("  the rule never holds: the run goes to its end time\n");
    return;
  }
  const auto& c = r.checks[*r.stop];
  const double saved = r.simulated_time > 0 ? 1 - c.time / r.simulated_time : 0;
  std::printf("  stops at %.3f s: %.5g +- %.3g, %.2f of the full run's SE from its figure; %.0f %% of the simulated time "
              "(about %.0f s of wall time) saved\n",
              c.time, c.value, c.se, std::abs(c.value - r.full_value) / r.full_se, 100 * saved, saved * r.wall_seconds);
}

}  // namespace wecopt::cli
