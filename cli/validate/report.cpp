#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace wecopt::validation {

using nlohmann::json;

VerdictCounts count_verdicts(const Report& r) {
  VerdictCounts c;
  for (const auto& row : r.rows)
    for (const auto& k : row.checks) {
      switch (k.verdict) {
        case Verdict::met: ++c.met; break;
        case Verdict::missed: ++c.missed; break;
        case Verdict::reported: ++c.reported; break;
        case Verdict::not_run: ++c.not_run; break;
      }
    }
  return c;
}

int exit_code(const Report& r) { return count_verdicts(r).missed > 0 ? 1 : 0; }

namespace {

json optional_number(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? json(*v) : json(nullptr);
}

json reference_json(const ReferenceResult& r) { return {{"value", optional_number(r.value)}, {"source", r.source}}; }

std::string number(std::optional<double> v) {
  if (!v || !std::isfinite(*v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", *v);
  return buf;
}

std::string with_unit(std::optional<double> v, const std::string& unit) {
  const std::string n = number(v);
  return n == "-" || unit.empty() ? n : n + " " + unit;
}

// A pipe inside a table cell is escaped, a line break becomes a space.
std::string cell(const std::string& s) {
  std::string out;
  for (char ch : s)
    if (ch == '|') out += "\\|";
    else out += ch == '\n' ? ' ' : ch;
  return out;
}

std::string reference_cell(const CheckResult& k) {
  std::string s;
  if (k.reference.value || !k.reference.source.empty())
    s = with_unit(k.reference.value, k.unit) + (k.reference.source.empty() ? "" : " (" + k.reference.source + ")");
  for (const auto& b : k.beside) s += (s.empty() ? "" : "; ") + with_unit(b.value, k.unit) + " (" + b.source + ")";
  return s.empty() ? "-" : s;
}

std::string mean_and_spread(double mean, const std::optional<double>& sd, int count, const std::string& unit) {
  std::string s = number(mean);
  if (sd) s += " ± " + number(*sd);
  if (!unit.empty()) s += " " + unit;
  if (count > 1) s += " (" + std::to_string(count) + " seeds)";
  return s;
}

std::string result_cell(const CheckResult& k) {
  std::string s = k.value && k.seed_values.size() > 1
                      ? mean_and_spread(*k.value, k.seed_sd, static_cast<int>(k.seed_values.size()), k.unit)
                      : with_unit(k.value, k.unit);
  if (k.difference_percent) {
    char buf[48];
    std::snprintf(buf, sizeof buf, " (%+.2f %%)", *k.difference_percent);
    s += buf;
  }
  if (k.baseline && k.against_baseline)
    s += "; baseline " + mean_and_spread(k.baseline->mean, k.baseline->sd, k.baseline->count, k.unit) + ": " +
         to_string(*k.against_baseline);
  if (!k.note.empty()) s = s == "-" ? k.note : s + " [" + k.note + "]";
  return s;
}

std::string cost_cell(const std::vector<CaseCost>& cases) {
  std::string s;
  for (const auto& c : cases) {
    if (c.state != "succeeded") {
      s += (s.empty() ? "" : "; ") + c.name + ": " + c.state;
      continue;
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s%s: %.3g s/s%s", s.empty() ? "" : "; ", c.name.c_str(), c.per_simulated_second(),
                  c.from_store ? " (from the store)" : "");
    s += buf;
    if (c.baseline_per_simulated_second && *c.baseline_per_simulated_second > 0) {
      std::snprintf(buf, sizeof buf, ", x%.2f of the baseline", c.per_simulated_second() / *c.baseline_per_simulated_second);
      s += buf;
    }
  }
  return s.empty() ? "-" : s;
}

}  // namespace

json report_json(const Report& r) {
  const VerdictCounts n = count_verdicts(r);
  json rows = json::array();
  for (const auto& row : r.rows) {
    json checks = json::array();
    for (const auto& k : row.checks) {
      json beside = json::array();
      for (const auto& b : k.beside) beside.push_back(reference_json(b));
      checks.push_back({{"name", k.name},
                        {"unit", k.unit},
                        {"reference", reference_json(k.reference)},
                        {"beside", beside},
                        {"band", k.band},
                        {"reason", k.reason},
                        {"value", optional_number(k.value)},
                        {"difference_percent", optional_number(k.difference_percent)},
                        {"verdict", to_string(k.verdict)},
                        {"note", k.note}});
      if (!k.seed_values.empty())
        checks.back()["seeds"] = {{"values", k.seed_values}, {"sd", optional_number(k.seed_sd)}, {"count", k.seed_values.size()}};
      if (k.baseline && k.against_baseline)
        checks.back()["baseline"] = {{"value", k.baseline->mean},
                                     {"sd", optional_number(k.baseline->sd)},
                                     {"count", k.baseline->count},
                                     {"separation", to_string(*k.against_baseline)}};
    }
    json cases = json::array();
    for (const auto& c : row.cases)
      cases.push_back({{"name", c.name},
                       {"state", c.state},
                       {"wall_seconds", c.wall_seconds},
                       {"simulated_seconds", c.simulated_seconds},
                       {"wall_seconds_per_simulated_second", c.per_simulated_second()},
                       {"particles", c.particles},
                       {"from_store", c.from_store},
                       {"baseline_wall_seconds_per_simulated_second", optional_number(c.baseline_per_simulated_second)},
                       {"solver_version", c.solver_version}});
    rows.push_back({{"name", row.name}, {"title", row.title}, {"checks", checks}, {"cases", cases}, {"figures", row.figures}});
  }
  return {{"tier", r.tier},
          {"scheme", r.scheme},
          {"numerics", r.numerics},
          {"seeds", r.seeds},
          {"perturbation", r.perturbation},
          {"baseline", r.baseline},
          {"report_only", r.report_only},
          {"solver_version", r.solver_version},
          {"catalogue", r.catalogue},
          {"wall_seconds", r.wall_seconds},
          {"verdicts", {{"met", n.met}, {"missed", n.missed}, {"reported", n.reported}, {"not_run", n.not_run}}},
          {"all_met", n.missed == 0},
          {"rows", rows}};
}

namespace {

// A check of a report.json as the statistics of its seeds: a report run
// without --seeds is one value and no spread.
std::optional<SeedStatistics> statistics_of(const json& check) {
  const json& v = check.value("value", json(nullptr));
  if (!v.is_number()) return std::nullopt;
  SeedStatistics s;
  s.mean = v.get<double>(), s.count = 1;
  if (const auto seeds = check.find("seeds"); seeds != check.end()) {
    s.count = seeds->value("count", 1);
    if (const auto sd = seeds->find("sd"); sd != seeds->end() && sd->is_number()) s.sd = sd->get<double>();
  }
  return s;
}

}  // namespace

void add_baseline(Report& r, const json& baseline) {
  std::map<std::string, double> cost;
  std::map<std::string, SeedStatistics> figure;
  for (const auto& row : baseline.at("rows")) {
    for (const auto& c : row.at("cases"))
      if (c.value("state", "") == "succeeded") cost[c.at("name")] = c.at("wall_seconds_per_simulated_second");
    for (const auto& k : row.value("checks", json::array()))
      if (auto s = statistics_of(k)) figure[row.at("name").get<std::string>() + "/" + k.at("name").get<std::string>()] = *s;
  }
  for (auto& row : r.rows) {
    for (auto& c : row.cases)
      if (auto it = cost.find(c.name); it != cost.end()) c.baseline_per_simulated_second = it->second;
    for (auto& k : row.checks) {
      const auto it = figure.find(row.name + "/" + k.name);
      if (it == figure.end() || !k.value) continue;
      SeedStatistics here;
      here.mean = *k.value, here.sd = k.seed_sd, here.count = std::max<int>(1, static_cast<int>(k.seed_values.size()));
      k.baseline = it->second;
      k.against_baseline = separation(here, it->second);
    }
  }
}

std::string report_markdown(const Report& r) {
  const VerdictCounts n = count_verdicts(r);
  std::ostringstream md;
  md << "# Validation report: tier " << r.tier << ", scheme " << r.scheme << "\n\n";
  md << "Solver " << r.solver_version << ", catalogue `" << r.catalogue << "`. ";
  if (r.report_only)
    md << "Report only: nothing was run; each case is the store's finished run of its hash, and a row with an "
          "unfinished case is not run. ";
  if (!r.numerics.empty()) md << "Numerics over the scheme's: `" << r.numerics.dump() << "`. ";
  if (r.seeds > 1) {
    char seeds[200];
    std::snprintf(seeds, sizeof seeds,
                  "Each case %d times, initial_perturbation seeds 0 (none) to %d of %.3g dx: each result is the seeds' mean "
                  "± their standard deviation, judged on the mean. ",
                  r.seeds, r.seeds - 1, r.perturbation);
    md << seeds;
  }
  if (!r.baseline.empty())
    md << "Beside `" << r.baseline << "`: a difference is beyond the spread when it exceeds twice the standard error of "
          "the two ensembles' means. ";
  char buf[200];
  std::snprintf(buf, sizeof buf, "%d met, %d missed, %d reported, %d not run; %.0f s of wall time.\n\n", n.met, n.missed,
                n.reported, n.not_run, r.wall_seconds);
  md << buf;
  // Cases an older solver computed (--accept-solver) are named, so no figure is taken for this version's.
  std::map<std::string, int> by_version;
  for (const auto& row : r.rows)
    for (const auto& c : row.cases)
      if (!c.solver_version.empty() && c.solver_version != r.solver_version) ++by_version[c.solver_version];
  for (const auto& [version, count] : by_version)
    md << count << (count == 1 ? " case was" : " cases were") << " computed by solver " << version
       << " (accepted for this one).\n\n";
  md << "| row | check | reference (source) | band | result | verdict | cost (wall s per simulated s) |\n";
  md << "|---|---|---|---|---|---|---|\n";
  for (const auto& row : r.rows) {
    bool first = true;
    for (const auto& k : row.checks) {
      md << "| " << (first ? cell(row.name) : "") << " | " << cell(k.name) << " | " << cell(reference_cell(k)) << " | "
         << cell(k.band) << " | " << cell(result_cell(k)) << " | "
         << (k.verdict == Verdict::missed || k.verdict == Verdict::met ? std::string("**") + to_string(k.verdict) + "**"
                                                                       : std::string(to_string(k.verdict)))
         << " | " << (first ? cell(cost_cell(row.cases)) : "") << " |\n";
      first = false;
    }
  }
  md << "\n## Why each band\n\n";
  for (const auto& row : r.rows) {
    md << "- **" << row.name << "** (" << row.title << ")";
    for (const auto& k : row.checks)
      if (!k.reason.empty()) md << "; " << k.name << ": " << k.reason;
    md << "\n";
  }
  bool any_figure = false;
  for (const auto& row : r.rows)
    for (const auto& f : row.figures) {
      if (!any_figure) md << "\n## Figures\n\n";
      any_figure = true;
      md << "- " << row.name << ": [" << f << "](" << f << ")\n";
    }
  return md.str();
}

}  // namespace wecopt::validation
