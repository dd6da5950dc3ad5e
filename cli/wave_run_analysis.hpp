#pragma once
// The analysis `wecopt analyze` writes for a finished wave-tank run: every
// elevation gauge (spectrum, dominant frequency, heights, Hm0, energy,
// RMSE against Stokes second order), velocity probes, energy windows (3.2)
// and the reflection from the far end by the two-gauge method, each set
// against the wave the case asked for.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wecopt::cli {

using RunSeries = std::map<std::string, std::map<std::string, std::vector<double>>>;

struct WaveAnalysisOptions {
  std::optional<double> spin_up;  // s; default: arrival at the farthest gauge + 3 periods
  std::optional<double> until;    // s; default: the end of the record
};

// `figures` is summary.json's "figures" (monitor -> figures), `series`
// what read_all_series returned.
nlohmann::json analyze_wave_run(const RunSeries& series, const nlohmann::json& figures,
                                const WaveAnalysisOptions& options);

}  // namespace wecopt::cli
