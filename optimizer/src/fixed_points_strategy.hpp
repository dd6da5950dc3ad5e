#pragma once
// The `grid` and `list` methods: a set of designs known in advance, asked
// in order. A grid is the full factorial over every variable's levels,
// last variable fastest; grid points that violate a constraint are left out.
#include <vector>

#include "strategy.hpp"

namespace wecopt::opt {

std::vector<std::vector<double>> full_factorial(const StudySpec& spec);

class FixedPointsStrategy : public Strategy {
 public:
  FixedPointsStrategy(Ledger& ledger, std::vector<std::vector<double>> designs, int fidelity);
  std::vector<Point> ask(std::size_t max_points) override;
  void told(const Evaluation&) override {}
  bool exhausted() const override { return cancelled_ || next_ >= designs_.size(); }
  void cancel() override { cancelled_ = true; }

 private:
  Ledger& ledger_;
  std::vector<std::vector<double>> designs_;
  int fidelity_;
  std::size_t next_ = 0;
  bool cancelled_ = false;
};

}  // namespace wecopt::opt
