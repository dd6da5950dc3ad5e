#include "multi_fidelity_strategy.hpp"

#include <algorithm>
#include <stdexcept>

namespace wecopt::opt {

MultiFidelityStrategy::MultiFidelityStrategy(const StudySpec& spec, Ledger& ledger,
                                             std::unique_ptr<Strategy> screening)
    : spec_(spec), ledger_(ledger), screening_(std::move(screening)) {}

std::vector<Point> MultiFidelityStrategy::ask(std::size_t max_points) {
  if (cancelled_) return {};
  if (!rerunning_) {
    if (!screening_->exhausted()) return screening_->ask(max_points);
    if (ledger_.in_flight() > 0) return {};
    choose_reruns();
  }
  std::vector<Point> out;
  while (next_ < queue_.size() && out.size() < max_points) {
    const auto [design, fidelity] = queue_[next_++];
    out.push_back(ledger_.issue(reruns_[design], fidelity));
  }
  return out;
}

void MultiFidelityStrategy::told(const Evaluation& evaluation) {
  if (evaluation.fidelity == 0 && !rerunning_) screening_->told(evaluation);
}

bool MultiFidelityStrategy::exhausted() const {
  if (cancelled_) return true;
  // Still screening: exhausted only once the re-runs are all asked.
  return rerunning_ && next_ >= queue_.size();
}

void MultiFidelityStrategy::cancel() {
  cancelled_ = true;
  screening_->cancel();
}

void MultiFidelityStrategy::choose_reruns() {
  rerunning_ = true;
  std::vector<const Evaluation*> coarse;
  for (const auto& e : ledger_.history())
    if (e.fidelity == 0 && !e.failed) coarse.push_back(&e);
  std::stable_sort(coarse.begin(), coarse.end(), [&](const Evaluation* a, const Evaluation* b) {
    return ledger_.better(a->objective, b->objective);
  });
  for (const auto* e : coarse) {
    if (int(reruns_.size()) >= spec_.resolution.rerun_best) break;
    if (std::find(reruns_.begin(), reruns_.end(), e->x) == reruns_.end()) reruns_.push_back(e->x);
  }
  for (int f = 1; f < int(spec_.resolution.dx_fractions.size()); ++f)
    for (std::size_t d = 0; d < reruns_.size(); ++d) queue_.emplace_back(d, f);
}

namespace {

// Ranks 1..n by objective among the designs with a value; 0 without one.
std::vector<int> ranks(const std::vector<std::optional<double>>& values, const Ledger& ledger) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values[i]) order.push_back(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return ledger.better(*values[a], *values[b]); });
  std::vector<int> out(values.size(), 0);
  for (std::size_t r = 0; r < order.size(); ++r) out[order[r]] = int(r + 1);
  return out;
}

}  // namespace

FidelityReport MultiFidelityStrategy::report() const {
  FidelityReport report;
  const auto& dx = spec_.resolution.dx_fractions;
  report.dx_fractions = dx;
  const std::size_t nf = dx.size();
  for (const auto& x : reruns_) {
    RerunDesign d;
    d.x = x;
    d.by_fidelity.assign(nf, std::nullopt);
    for (const auto& e : ledger_.history())
      if (e.x == x && !e.failed && (e.fidelity > 0 || !d.by_fidelity[0])) d.by_fidelity[std::size_t(e.fidelity)] = e;
    report.designs.push_back(std::move(d));
  }
  std::vector<std::vector<int>> rank_at(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    std::vector<std::optional<double>> values;
    for (const auto& d : report.designs)
      values.push_back(d.by_fidelity[f] ? std::optional<double>(d.by_fidelity[f]->objective) : std::nullopt);
    rank_at[f] = ranks(values, ledger_);
  }
  bool held = !report.designs.empty();
  std::vector<std::optional<double>> coarse_of_complete, fine_of_complete;
  for (std::size_t i = 0; i < report.designs.size(); ++i) {
    auto& d = report.designs[i];
    for (std::size_t f = 0; f < nf; ++f) d.rank_by_fidelity.push_back(rank_at[f][i]);
    const auto& coarse = d.by_fidelity.front();
    const auto& fine = d.by_fidelity.back();
    if (coarse && fine) {
      d.objective_change = fine->objective - coarse->objective;
      coarse_of_complete.push_back(coarse->objective);
      fine_of_complete.push_back(fine->objective);
    } else {
      held = false;
    }
    if (nf == 3 && d.by_fidelity[0] && d.by_fidelity[1] && d.by_fidelity[2]) {
      for (const auto& [name, f_fine] : d.by_fidelity[2]->figures) {
        const auto& medium = d.by_fidelity[1]->figures;
        const auto& coarse3 = d.by_fidelity[0]->figures;
        if (!medium.count(name) || !coarse3.count(name)) continue;
        try {
          d.gci[name] = grid_convergence(f_fine, medium.at(name), coarse3.at(name), dx[2], dx[1], dx[0]);
        } catch (const std::invalid_argument&) {
          // A zero finest value has no relative GCI; the figure is left out.
        }
      }
    }
  }
  report.ranking_held = held && ranks(coarse_of_complete, ledger_) == ranks(fine_of_complete, ledger_);
  return report;
}

}  // namespace wecopt::opt
