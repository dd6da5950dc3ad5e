#pragma once
// The study's variables seen as the unit box the optimisers work in:
// u in [0, 1]^d maps to x = min + u (max - min), then snaps to the
// variable's levels or lattice. Linear constraints a.x <= b stay linear in
// u (on the relaxed, unsnapped values), so NLopt and the surrogate can use
// them directly.
#include <vector>

#include <Eigen/Dense>

#include "wecopt/optimizer/study_spec.hpp"

namespace wecopt::opt {

class DesignSpace {
 public:
  explicit DesignSpace(const StudySpec& spec);

  std::size_t dimension() const { return lower_.size(); }
  // Physical values of a unit point, before snapping.
  std::vector<double> relaxed(const std::vector<double>& u) const;
  // Nearest level or lattice value of each variable, within its bounds.
  std::vector<double> snap(const std::vector<double>& x) const;
  std::vector<double> to_unit(const std::vector<double>& x) const;
  std::vector<double> from_unit(const std::vector<double>& u) const { return snap(relaxed(u)); }

  bool feasible(const std::vector<double>& x, double tolerance = 1e-9) const;
  // Nearest point of the unit box that satisfies every constraint
  // (Dykstra's alternating projections onto the box and each half-space).
  std::vector<double> project_unit(const std::vector<double>& u) const;

  // Constraints in unit coordinates: rows of A_u u <= b_u.
  const Eigen::MatrixXd& unit_constraint_matrix() const { return a_unit_; }
  const Eigen::VectorXd& unit_constraint_bound() const { return b_unit_; }
  bool constrained() const { return a_unit_.rows() > 0; }

 private:
  const StudySpec& spec_;
  std::vector<double> lower_, upper_;
  Eigen::MatrixXd a_unit_;
  Eigen::VectorXd b_unit_;
};

}  // namespace wecopt::opt
