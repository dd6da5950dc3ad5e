#include "design_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace wecopt::opt {

namespace {
// 2.3 + 14 x 0.1 is 3.6999999999999997 in binary: a lattice point is the
// double nearest its decimal, so designs, case names and the cache agree
// with what the study file wrote.
double on_lattice(double x) {
  char s[32];
  std::snprintf(s, sizeof s, "%.12g", x);
  return std::strtod(s, nullptr);
}
}  // namespace

DesignSpace::DesignSpace(const StudySpec& spec) : spec_(spec) {
  const std::size_t d = spec.variables.size();
  for (const auto& v : spec.variables) lower_.push_back(v.min), upper_.push_back(v.max);
  a_unit_.resize(Eigen::Index(spec.constraints.size()), Eigen::Index(d));
  b_unit_.resize(Eigen::Index(spec.constraints.size()));
  for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
    const auto& c = spec.constraints[k];
    double shift = 0;
    for (std::size_t i = 0; i < d; ++i) {
      a_unit_(Eigen::Index(k), Eigen::Index(i)) = c.coefficients[i] * (upper_[i] - lower_[i]);
      shift += c.coefficients[i] * lower_[i];
    }
    b_unit_(Eigen::Index(k)) = c.bound - shift;
  }
}

std::vector<double> DesignSpace::relaxed(const std::vector<double>& u) const {
  std::vector<double> x(u.size());
  for (std::size_t i = 0; i < u.size(); ++i)
    x[i] = lower_[i] + std::clamp(u[i], 0.0, 1.0) * (upper_[i] - lower_[i]);
  return x;
}

std::vector<double> DesignSpace::snap(const std::vector<double>& x) const {
  std::vector<double> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto& v = spec_.variables[i];
    const double xi = std::clamp(x[i], v.min, v.max);
    if (v.discrete()) {
      auto it = std::lower_bound(v.levels.begin(), v.levels.end(), xi);
      if (it == v.levels.end()) it = std::prev(it);
      if (it != v.levels.begin() && std::abs(*std::prev(it) - xi) <= std::abs(*it - xi)) it = std::prev(it);
      out[i] = *it;
    } else if (v.step) {
      const double last = std::floor((v.max - v.min) / *v.step + 1e-9);
      out[i] = on_lattice(v.min + std::clamp(std::round((xi - v.min) / *v.step), 0.0, last) * *v.step);
    } else {
      out[i] = xi;
    }
  }
  return out;
}

std::vector<double> DesignSpace::to_unit(const std::vector<double>& x) const {
  std::vector<double> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) u[i] = (x[i] - lower_[i]) / (upper_[i] - lower_[i]);
  return u;
}

bool DesignSpace::feasible(const std::vector<double>& x, double tolerance) const {
  for (const auto& c : spec_.constraints) {
    double a = 0;
    for (std::size_t i = 0; i < x.size(); ++i) a += c.coefficients[i] * x[i];
    if (a > c.bound + tolerance * std::max(1.0, std::abs(c.bound))) return false;
  }
  return true;
}

std::vector<double> DesignSpace::project_unit(const std::vector<double>& u0) const {
  const Eigen::Index d = Eigen::Index(u0.size()), m = a_unit_.rows();
  Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(u0.data(), d).cwiseMax(0.0).cwiseMin(1.0);
  if (m == 0 || ((a_unit_ * u).array() <= b_unit_.array() + 1e-12).all()) return {u.data(), u.data() + d};
  // Dykstra (Boyle and Dykstra 1986): one correction vector per set makes
  // the alternating projections converge to the nearest point, not just a
  // feasible one.
  std::vector<Eigen::VectorXd> correction(std::size_t(m + 1), Eigen::VectorXd::Zero(d));
  for (int sweep = 0; sweep < 2000; ++sweep) {
    const Eigen::VectorXd start = u;
    for (Eigen::Index k = 0; k <= m; ++k) {
      Eigen::VectorXd y = u + correction[std::size_t(k)];
      Eigen::VectorXd p;
      if (k == m) {
        p = y.cwiseMax(0.0).cwiseMin(1.0);
      } else {
        const Eigen::VectorXd a = a_unit_.row(k).transpose();
        const double excess = a.dot(y) - b_unit_(k), norm2 = a.squaredNorm();
        p = (excess > 0 && norm2 > 0) ? Eigen::VectorXd(y - (excess / norm2) * a) : y;
      }
      correction[std::size_t(k)] = y - p;
      u = p;
    }
    if ((u - start).norm() < 1e-13) break;
  }
  return {u.data(), u.data() + d};
}

}  // namespace wecopt::opt
