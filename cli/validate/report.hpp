#pragma once
// The validation report: each row's checks (reference and source, band,
// result, verdict) and each case's cost, as report.json and report.md.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "band.hpp"
#include "ensemble.hpp"

namespace wecopt::validation {

struct ReferenceResult {
  std::optional<double> value;
  std::string source;
};

struct CheckResult {
  std::string name, unit;
  ReferenceResult reference;
  std::vector<ReferenceResult> beside;
  std::string band, reason;
  std::optional<double> value;
  std::optional<double> difference_percent;  // against the reference, when there is one
  Verdict verdict = Verdict::not_run;
  std::string note;  // why a figure could not be made
  // Under --seeds N: each seed's value (seed 0 the unperturbed case) and
  // their standard deviation; `value` is then their mean.
  std::vector<double> seed_values;
  std::optional<double> seed_sd;
  // Under --baseline: the same check in that report, and whether the
  // difference from it exceeds the two ensembles' spread.
  std::optional<SeedStatistics> baseline;
  std::optional<Separation> against_baseline;
};

struct CaseCost {
  std::string name, state;
  double wall_seconds = 0, simulated_seconds = 0;
  long particles = 0;
  bool from_store = false;  // not run by this invocation
  std::optional<double> baseline_per_simulated_second;  // the same case in the --baseline report
  std::string solver_version;  // the solver that computed it, when known
  double per_simulated_second() const { return simulated_seconds > 0 ? wall_seconds / simulated_seconds : 0; }
};

struct RowResult {
  std::string name, title;
  std::vector<CheckResult> checks;
  std::vector<CaseCost> cases;
  std::vector<std::string> figures;  // SVG files beside the report
};

struct Report {
  std::string tier, scheme, solver_version, catalogue;
  nlohmann::json numerics = nlohmann::json::object();  // --numerics' settings over the scheme's
  int seeds = 1;
  double perturbation = 0;  // the seeds' initial_perturbation amplitude, in dx
  std::string baseline;     // the --baseline report's file
  bool report_only = false; // --report-only: nothing ran, unfinished rows are not run
  double wall_seconds = 0;
  std::vector<RowResult> rows;
};

struct VerdictCounts {
  int met = 0, missed = 0, reported = 0, not_run = 0;
};
VerdictCounts count_verdicts(const Report& r);
// 0 when no band was missed, 1 otherwise.
int exit_code(const Report& r);

nlohmann::json report_json(const Report& r);
// Sets each case's baseline cost and each check's baseline figure with the
// separation from it, from an earlier report.json (e.g. the default
// scheme's), matched by case name and by row and check name.
void add_baseline(Report& r, const nlohmann::json& baseline);
std::string report_markdown(const Report& r);

}  // namespace wecopt::validation
