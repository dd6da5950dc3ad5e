#pragma once
// The driver's record of every point it asked: ids, what is in flight, the
// told evaluations in order, and the best per fidelity. Strategies ask the
// ledger to issue points, so ids and history are one sequence for a study.
#include <map>
#include <optional>
#include <vector>

#include "wecopt/optimizer/evaluation.hpp"
#include "wecopt/optimizer/study_spec.hpp"

namespace wecopt::opt {

class Ledger {
 public:
  explicit Ledger(const StudySpec& spec);

  Point issue(const std::vector<double>& x, int fidelity);
  // Validates the outcome against the study and records it.
  const Evaluation& record(PointId id, const Outcome& outcome);

  bool is_in_flight(PointId id) const { return in_flight_.count(id) > 0; }
  std::size_t in_flight() const { return in_flight_.size(); }
  std::size_t issued() const { return next_id_; }
  const History& history() const { return history_; }
  // Best successful evaluation at a fidelity.
  std::optional<Evaluation> best(int fidelity) const;
  // True when `a` is a better objective value than `b` for the study's sense.
  bool better(double a, double b) const;
  // The objective as a value to minimise.
  double to_minimise(double objective) const;

 private:
  const StudySpec& spec_;
  PointId next_id_ = 0;
  std::map<PointId, Point> in_flight_;
  History history_;
  std::map<int, std::size_t> best_index_;  // fidelity -> index in history_
};

}  // namespace wecopt::opt
