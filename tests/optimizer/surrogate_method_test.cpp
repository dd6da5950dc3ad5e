// Bayesian optimisation: the known Branin minimum within a budget, fewer
// evaluations than DIRECT-L to a tolerance, batches of k, determinism.
#include <gtest/gtest.h>

#include <iostream>

#include "analytic_device.hpp"
#include "wecopt/optimizer/gaussian_process.hpp"

using namespace wecopt::opt;
using namespace wecopt::opt::testing;
using nlohmann::json;

namespace {

json surrogate_study(int budget, json extra = json::object()) {
  json j = study_2d(-5, 10, 0, 15);
  j["method"] = {{"kind", "surrogate"}, {"max_evaluations", budget}, {"initial_points", 8}, {"seed", 5}};
  for (const auto& [k, v] : extra.items()) j["method"][k] = v;
  return j;
}

std::function<Outcome(const Point&)> branin_device() {
  return [](const Point& p) { return outcome_of(branin(p.x), 1); };
}

}  // namespace

TEST(GaussianProcess, InterpolatesASmoothFunctionAndIsUncertainAwayFromData) {
  // sin(2 pi u) sampled at 9 points of [0, 1]; checked at the midpoints.
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  for (int i = 0; i <= 8; ++i) x.push_back({i / 8.0}), y.push_back(std::sin(2 * M_PI * i / 8.0));
  GaussianProcess gp(Kernel::matern52, 1e-8);
  gp.fit(x, y, 1);
  for (int i = 0; i < 8; ++i) {
    const double u = (i + 0.5) / 8.0;
    EXPECT_NEAR(gp.predict({u}).mean, std::sin(2 * M_PI * u), 0.02) << u;  // tolerance 2 % of the amplitude
  }
  EXPECT_LT(gp.predict({0.5}).sd, 1e-2);
  GaussianProcess se(Kernel::squared_exponential, 1e-8);
  se.fit(x, y, 1);
  EXPECT_NEAR(se.predict({0.3125}).mean, std::sin(2 * M_PI * 0.3125), 0.02);
}

TEST(GaussianProcess, ExpectedImprovementMatchesTheClosedForm) {
  // mean = best: EI = sd * phi(0) = sd / sqrt(2 pi) (Jones et al. 1998, eq. 15).
  EXPECT_NEAR(expected_improvement(1.0, 0.5, 1.0, 0.0), 0.5 / std::sqrt(2 * M_PI), 1e-14);
  EXPECT_DOUBLE_EQ(expected_improvement(2.0, 0.0, 1.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(expected_improvement(0.25, 0.0, 1.0, 0.0), 0.75);
}

TEST(SurrogateMethod, FindsTheBraninMinimumWithinItsBudget) {
  // Budget 40 (8 initial), tolerance 1e-2 on f (minimum 0.397887, Dixon and Szego 1978).
  StudyDriver driver(parse_study(surrogate_study(40)));
  run_study(driver, branin_device());
  ASSERT_TRUE(driver.finished());
  EXPECT_EQ(driver.history().size(), 40u);
  EXPECT_NEAR(driver.best()->objective, kBraninMinimum, 1e-2);
}

TEST(SurrogateMethod, NeedsFewerEvaluationsThanDirectL) {
  // Branin, tolerance 1e-3 on f. Both methods measured here; the numbers are printed.
  const double tolerance = 1e-3;
  StudyDriver bo(parse_study(surrogate_study(60)));
  run_study(bo, branin_device());
  const auto bo_count = evaluations_to_reach(bo.history(), kBraninMinimum, tolerance);

  json direct_study = study_2d(-5, 10, 0, 15);
  direct_study["method"] = {{"kind", "nlopt"}, {"algorithm", "GN_DIRECT_L"}, {"max_evaluations", 2000},
                            {"xtol_rel", 0}, {"ftol_rel", 0}};
  StudyDriver direct(parse_study(direct_study));
  run_study(direct, branin_device());
  const auto direct_count = evaluations_to_reach(direct.history(), kBraninMinimum, tolerance);

  std::cout << "[ measured ] Branin to |f - f*| <= " << tolerance << ": surrogate " << bo_count
            << " evaluations, GN_DIRECT_L " << direct_count << " evaluations\n";
  ASSERT_GT(bo_count, 0u) << "surrogate did not reach the tolerance in 60 evaluations";
  ASSERT_GT(direct_count, 0u) << "DIRECT-L did not reach the tolerance in 2000 evaluations";
  EXPECT_LT(bo_count, direct_count);
}

TEST(SurrogateMethod, KeepsABatchOfKPointsInFlight) {
  for (const std::string heuristic : {"kriging_believer", "constant_liar"}) {
    StudyDriver driver(parse_study(surrogate_study(32, {{"batch", 4}, {"batch_heuristic", heuristic}})));
    std::size_t rounds = 0;
    while (!driver.finished()) {
      auto points = driver.ask(10);
      ASSERT_EQ(points.size(), 4u) << heuristic << " round " << rounds;
      for (std::size_t i = 0; i < points.size(); ++i)
        for (std::size_t k = 0; k < i; ++k) EXPECT_NE(points[i].x, points[k].x);
      for (auto it = points.rbegin(); it != points.rend(); ++it) driver.tell(it->id, outcome_of(branin(it->x), 1));
      ++rounds;
    }
    EXPECT_EQ(rounds, 8u);
    // Budget 32 in batches of 4, tolerance 5e-2 on f.
    EXPECT_NEAR(driver.best()->objective, kBraninMinimum, 5e-2) << heuristic;
  }
}

TEST(SurrogateMethod, AsksOnlyWhatFreesUpAsynchronously) {
  StudyDriver driver(parse_study(surrogate_study(20, {{"batch", 3}})));
  auto points = driver.ask(10);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_TRUE(driver.ask(10).empty());
  driver.tell(points[1].id, outcome_of(branin(points[1].x), 1));
  EXPECT_EQ(driver.ask(10).size(), 1u);  // one worker freed
}

TEST(SurrogateMethod, IsDeterministicGivenItsSeedAndSkipsFailures) {
  History runs[2];
  for (auto& h : runs) {
    StudyDriver driver(parse_study(surrogate_study(20, {{"batch", 2}})));
    run_study(driver, [](const Point& p) {
      return p.x[1] > 13 ? Outcome::failure_of("mesh error") : outcome_of(branin(p.x), 1);
    }, 2);
    h = driver.history();
  }
  ASSERT_EQ(runs[0].size(), 20u);
  for (std::size_t i = 0; i < runs[0].size(); ++i) EXPECT_EQ(runs[0][i].x, runs[1][i].x) << i;
}

TEST(SurrogateMethod, RespectsConstraints) {
  // min (x1 - 2)^2 + (x2 - 2)^2 with x1 + x2 <= 2 on [0, 3]^2: minimum 2 at (1, 1).
  json j = study_2d(0, 3, 0, 3);
  j["constraints"] = {{{"expr", {{"x1", 1}, {"x2", 1}}}, {"le", 2}}};
  j["method"] = {{"kind", "surrogate"}, {"max_evaluations", 25}, {"seed", 2}};
  StudyDriver driver(parse_study(j));
  run_study(driver, [](const Point& p) {
    return outcome_of(std::pow(p.x[0] - 2, 2) + std::pow(p.x[1] - 2, 2), 1);
  });
  for (const auto& e : driver.history()) EXPECT_LE(e.x[0] + e.x[1], 2 + 1e-9);
  EXPECT_NEAR(driver.best()->objective, 2.0, 1e-2);  // budget 25, tolerance 1e-2
}
