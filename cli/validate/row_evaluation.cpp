#include "row_evaluation.hpp"

#include <cmath>
#include <set>

namespace wecopt::validation {

namespace {

// A reference's value, or the reason it could not be read into `note`.
std::optional<double> reference_value(const Reference& r, Tier tier, const std::string& variant, RunsByVariant& runs,
                                      std::string& note) {
  if (r.value) return r.value;
  if (r.figure.is_null()) return std::nullopt;
  try {
    return figure_value(for_tier(r.figure, tier), variant, runs);
  } catch (const FigureError& e) {
    note += (note.empty() ? "" : "; ") + std::string("reference: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace

RowResult evaluate_row(const Row& row, Tier tier, RunsByVariant& runs) {
  RowResult out;
  out.name = row.name, out.title = row.title;
  const std::string first = row.variants.front().name;
  const bool runs_here = row.runs_in(tier);
  for (const Check& check : row.checks) {
    CheckResult k;
    k.name = check.name, k.unit = check.unit;
    k.reference.source = check.reference.source;
    k.reference.value = check.reference.value;
    auto band = check.bands.find(tier);
    if (!runs_here || band == check.bands.end()) {
      // Shown with the band of the tier that checks it, so the catalogue reads whole.
      if (runs_here) continue;
      const auto& other = check.bands.begin()->second;
      k.band = describe(other, check.unit) + " (" + to_string(check.bands.begin()->first) + " tier)";
      k.reason = other.reason;
      k.verdict = Verdict::not_run;
      k.note = std::string("not in the ") + to_string(tier) + " tier";
      for (const auto& b : check.beside) k.beside.push_back({b.value, b.source});
      out.checks.push_back(std::move(k));
      continue;
    }
    k.band = describe(band->second, check.unit);
    k.reason = band->second.reason;
    try {
      k.value = figure_value(for_tier(check.figure, tier), first, runs);
    } catch (const FigureError& e) {
      k.note = e.what();
    }
    k.reference.value = reference_value(check.reference, tier, first, runs, k.note);
    for (const auto& b : check.beside) k.beside.push_back({reference_value(b, tier, first, runs, k.note), b.source});
    if (k.value && k.reference.value && *k.reference.value != 0)
      k.difference_percent = 100 * (*k.value / *k.reference.value - 1);
    k.verdict = judge(band->second, k.value, k.reference.value);
    out.checks.push_back(std::move(k));
  }
  for (const auto& [variant, files] : runs) {
    if (!files) continue;
    const CaseRun& r = files->run();
    CaseCost c;
    c.name = r.case_name, c.state = r.state, c.from_store = r.from_store, c.solver_version = r.solver_version;
    c.wall_seconds = r.wall_seconds, c.simulated_seconds = r.end_time;
    try {
      if (r.state == "succeeded") c.particles = files->summary().at("particles").at("total").get<long>();
    } catch (const std::exception&) {
      c.particles = 0;
    }
    out.cases.push_back(std::move(c));
  }
  return out;
}

namespace {

std::optional<double> mean_of(const std::vector<std::optional<double>>& values) {
  std::vector<double> present;
  for (const auto& v : values)
    if (v && std::isfinite(*v)) present.push_back(*v);
  if (present.empty()) return std::nullopt;
  return seed_statistics(present).mean;
}

const Band* band_of(const Row& row, const std::string& check, Tier tier) {
  for (const Check& c : row.checks)
    if (c.name == check)
      if (auto b = c.bands.find(tier); b != c.bands.end()) return &b->second;
  return nullptr;
}

}  // namespace

RowResult evaluate_row(const Row& row, Tier tier, std::vector<RunsByVariant>& seeds) {
  if (seeds.size() == 1) return evaluate_row(row, tier, seeds.front());
  std::vector<RowResult> each;
  for (auto& runs : seeds) each.push_back(evaluate_row(row, tier, runs));
  RowResult out = each.front();
  for (std::size_t c = 0; c < out.checks.size(); ++c) {
    CheckResult& k = out.checks[c];
    if (k.verdict == Verdict::not_run) continue;
    std::vector<std::optional<double>> references;
    std::vector<std::vector<std::optional<double>>> beside(k.beside.size());
    std::set<std::string> notes;
    k.seed_values.clear();
    for (std::size_t s = 0; s < each.size(); ++s) {
      const CheckResult& e = each[s].checks[c];
      references.push_back(e.reference.value);
      for (std::size_t b = 0; b < beside.size(); ++b) beside[b].push_back(e.beside[b].value);
      if (e.value && std::isfinite(*e.value)) k.seed_values.push_back(*e.value);
      if (!e.note.empty()) notes.insert("seed " + std::to_string(s) + ": " + e.note);
    }
    const SeedStatistics st = seed_statistics(k.seed_values);
    k.value = st.count > 0 ? std::optional<double>(st.mean) : std::nullopt;
    k.seed_sd = st.sd;
    k.reference.value = mean_of(references);
    for (std::size_t b = 0; b < beside.size(); ++b) k.beside[b].value = mean_of(beside[b]);
    k.note.clear();
    for (const auto& n : notes) k.note += (k.note.empty() ? "" : "; ") + n;
    k.difference_percent.reset();
    if (k.value && k.reference.value && *k.reference.value != 0)
      k.difference_percent = 100 * (*k.value / *k.reference.value - 1);
    // A seed that gave no figure (a run that failed, a record too short)
    // misses the band as a single run without it would.
    const bool every_seed = k.seed_values.size() == each.size();
    if (const Band* band = band_of(row, k.name, tier))
      k.verdict = judge(*band, every_seed ? k.value : std::nullopt, k.reference.value);
  }
  for (std::size_t s = 1; s < each.size(); ++s)
    out.cases.insert(out.cases.end(), each[s].cases.begin(), each[s].cases.end());
  return out;
}

}  // namespace wecopt::validation
