#pragma once
// A test "device" that is a pure function of the design: no SPH. Each
// evaluates a figure at every sea state so the driver's aggregation runs.
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/optimizer/study_driver.hpp"

namespace wecopt::opt::testing {

using Objective = std::function<double(const std::vector<double>&)>;

// Branin-Hoo on x1 in [-5, 10], x2 in [0, 15]; minimum 0.397887357729738
// at (-pi, 12.275), (pi, 2.275), (9.42478, 2.475) (Dixon and Szego 1978).
inline double branin(const std::vector<double>& x) {
  const double a = 1, b = 5.1 / (4 * M_PI * M_PI), c = 5 / M_PI, r = 6, s = 10, t = 1 / (8 * M_PI);
  const double q = x[1] - b * x[0] * x[0] + c * x[0] - r;
  return a * q * q + s * (1 - t) * std::cos(x[0]) + s;
}
constexpr double kBraninMinimum = 0.397887357729738;

inline double rosenbrock(const std::vector<double>& x) {
  return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
}

// An outcome with figure `figure` = objective at every sea state (so the
// weighted mean equals the objective) and "extra" = 2 * objective.
inline Outcome outcome_of(double value, std::size_t sea_states, const std::string& figure = "f") {
  std::vector<Figures> per(sea_states, Figures{{figure, value}, {"extra", 2 * value}});
  return Outcome::success(per);
}

// Runs the study to the end, `workers` points at a time, told in reverse
// order so the driver sees outcomes arrive out of order.
inline void run_study(StudyDriver& driver, const std::function<Outcome(const Point&)>& evaluate,
                      std::size_t workers = 1, std::size_t max_rounds = 100000) {
  for (std::size_t round = 0; round < max_rounds && !driver.finished(); ++round) {
    auto points = driver.ask(workers);
    if (points.empty()) break;
    for (auto it = points.rbegin(); it != points.rend(); ++it) driver.tell(it->id, evaluate(*it));
  }
}

// Evaluations (1-based) until best_so_far is within `tolerance` of `target`;
// 0 if never.
inline std::size_t evaluations_to_reach(const History& history, double target, double tolerance) {
  for (const auto& e : history)
    if (std::isfinite(e.best_so_far) && std::abs(e.best_so_far - target) <= tolerance) return e.sequence + 1;
  return 0;
}

// A two-variable study skeleton; the caller adds the method.
inline nlohmann::json study_2d(double x1_min, double x1_max, double x2_min, double x2_max,
                               const std::string& sense = "minimise") {
  return {{"device", "analytic"},
          {"sea_states", {{{"kind", "regular"}, {"H", 2.5}, {"T", 8.0}}}},
          {"variables", {{{"name", "x1"}, {"min", x1_min}, {"max", x1_max}},
                         {{"name", "x2"}, {"min", x2_min}, {"max", x2_max}}}},
          {"objective", {{"figure", "f"}, {"sense", sense}}},
          {"resolution", {{"dx", 0.025}}}};
}

}  // namespace wecopt::opt::testing
