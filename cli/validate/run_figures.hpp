#pragma once
// The figures a validation check reads from its finished runs, by kind:
//
//   summary               {"pointer": "/figures/buoy/mean_power"}: a number in summary.json
//   analysis              {"pointer": "/gauges/g/rmse_m", "spin_up": s, "until": s}: a number in
//                         what `wecopt analyze` writes (waves and devices)
//   level_drift           {"gauge": g, "window": s}: the change of an elevation gauge's level
//                         from the first to the last `window` seconds, in dx
//   hydrostatic_pressure  {"gauge": p, "still_level": z, "from": s, "statistic":
//                         "mean_error_percent" | "sd_percent"}: a pressure probe against
//                         rho0 g (still_level - z)
//   lost_percent          {}: fluid particles lost, % of the fluid
//   draft                 {"body": b, "gauges": [g...], "from": s}: the water level beside the
//                         body (elevation gauges) minus its bottom, m
//   archimedes_draft      {"body": b}: a rectangular body's draft by Archimedes, m
//   spread_percent        {"cases": [v...], "of": figure}: sample sd over the mean, %
//   difference_percent    {"cases": [a, b], "of": figure}: b / a - 1, %
//
// Each reads the row's variant named by "case" (default: the row's first).
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "../wave_run_analysis.hpp"

namespace wecopt::validation {

// What the store says of one case of a validation run.
struct CaseRun {
  std::string variant, case_name;
  nlohmann::json case_json;  // canonical, as stored
  std::string state;         // succeeded, failed, cancelled, ...
  std::string solver_version;  // the solver that computed it (an accepted older one, for a cached case)
  std::string error;
  std::filesystem::path dir;  // holds summary.json and results.h5
  double wall_seconds = 0, end_time = 0;
  bool from_store = false;  // answered by the cache or by an earlier validate run
};

// A figure that cannot be made, and why.
class FigureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One run's files, read when first asked for.
class RunFiles {
 public:
  explicit RunFiles(CaseRun run) : run_(std::move(run)) {}
  const CaseRun& run() const { return run_; }
  const nlohmann::json& summary();
  const cli::RunSeries& series();
  const nlohmann::json& analysis(std::optional<double> spin_up, std::optional<double> until);
  // One series of a monitor, or FigureError naming what is missing.
  const std::vector<double>& series(const std::string& monitor, const std::string& name);

 private:
  CaseRun run_;
  std::optional<nlohmann::json> summary_;
  std::optional<cli::RunSeries> series_;
  std::map<std::pair<double, double>, nlohmann::json> analyses_;
};

using RunsByVariant = std::map<std::string, RunFiles*>;

// Throws FigureError when the figure cannot be made (a case that did not
// succeed, a missing gauge, an analysis that cannot be done).
double figure_value(const nlohmann::json& spec, const std::string& default_variant, RunsByVariant& runs);

// The lowest point of a body as the case places it (before it moves).
double body_bottom_at_rest(const nlohmann::json& body);

// Mean of y over the samples with from <= t <= to.
double mean_over(const std::vector<double>& t, const std::vector<double>& y, double from, double to);

}  // namespace wecopt::validation
