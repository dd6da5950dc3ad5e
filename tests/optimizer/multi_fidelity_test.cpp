// Grid convergence index on synthetic sequences of known order, and the
// multi-fidelity screening that re-runs the best designs at finer dx.
#include <gtest/gtest.h>

#include "analytic_device.hpp"
#include "wecopt/optimizer/convergence_index.hpp"

using namespace wecopt::opt;
using namespace wecopt::opt::testing;
using nlohmann::json;

TEST(GridConvergence, RecoversTheOrderOfASyntheticSequence) {
  // f(h) = 3 + 0.5 h^2 at h = 0.01, 0.02, 0.04: p = 2 and f0 = 3 exactly;
  // GCI_fine = 1.25 |f2 - f1| / f1 / (r^p - 1) (Roache 1994).
  auto f = [](double h) { return 3.0 + 0.5 * h * h; };
  const auto g = grid_convergence(f(0.01), f(0.02), f(0.04), 0.01, 0.02, 0.04);
  EXPECT_NEAR(g.observed_order, 2.0, 1e-9);
  EXPECT_NEAR(g.extrapolated, 3.0, 1e-12);
  EXPECT_NEAR(g.gci_fine, 1.25 * std::abs(f(0.02) - f(0.01)) / f(0.01) / 3.0, 1e-15);
  EXPECT_FALSE(g.oscillatory);
  EXPECT_TRUE(g.asymptotic());
}

TEST(GridConvergence, HandlesUnequalRefinementRatios) {
  // f(h) = 1 - 2 h^1.5 at h = 0.01, 0.015, 0.03 (r21 = 1.5, r32 = 2): p = 1.5
  // from the fixed-point iteration of Celik et al. (2008), tolerance 1e-8.
  auto f = [](double h) { return 1.0 - 2.0 * std::pow(h, 1.5); };
  const auto g = grid_convergence(f(0.01), f(0.015), f(0.03), 0.01, 0.015, 0.03);
  EXPECT_NEAR(g.observed_order, 1.5, 1e-8);
  EXPECT_NEAR(g.extrapolated, 1.0, 1e-10);
}

TEST(GridConvergence, FlagsOscillationAndConvergedValues) {
  const auto osc = grid_convergence(1.0, 1.1, 0.8, 0.01, 0.02, 0.04);
  EXPECT_TRUE(osc.oscillatory);
  const auto flat = grid_convergence(2.0, 2.0, 2.0, 0.01, 0.02, 0.04);
  EXPECT_TRUE(flat.converged);
  EXPECT_DOUBLE_EQ(flat.gci_fine, 0.0);
  EXPECT_THROW(grid_convergence(1, 2, 3, 0.02, 0.01, 0.04), std::invalid_argument);
}

namespace {

// A grid over x1 in {0..4}, x2 in {0, 1}, at three resolutions. The
// "discretisation error" of the figure is 40 dx^2 (order 2), so designs keep
// their ranking only if their coarse differences exceed it.
json fidelity_study(int rerun_best) {
  json j = study_2d(0, 4, 0, 1);
  j["variables"][0] = {{"name", "x1"}, {"min", 0}, {"max", 4}, {"step", 1}};
  j["variables"][1] = {{"name", "x2"}, {"levels", {0, 1}}};
  j["resolution"] = {{"fidelities", {0.1, 0.05, 0.025}}, {"rerun_best", rerun_best}};
  j["method"] = {{"kind", "grid"}};
  return j;
}

double figure(const std::vector<double>& x, double dx) { return std::pow(x[0] - 2, 2) + x[1] + 40 * dx * dx; }

}  // namespace

TEST(MultiFidelity, ScreensCoarseThenReRunsTheBestAtEachFinerResolution) {
  StudyDriver driver(parse_study(fidelity_study(3)));
  std::vector<int> fidelities_asked;
  run_study(driver, [&](const Point& p) {
    fidelities_asked.push_back(p.fidelity);
    return outcome_of(figure(p.x, p.dx_fraction), 1);
  }, 4);
  ASSERT_TRUE(driver.finished());
  ASSERT_EQ(driver.history().size(), 10u + 3 + 3);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(fidelities_asked[i], 0) << "screening comes first";
  // The best design at the finest resolution: (2, 0) with figure 0 + 40 * 0.025^2.
  EXPECT_EQ(driver.best()->fidelity, 2);
  EXPECT_EQ(driver.best()->x, (std::vector<double>{2, 0}));

  const auto report = *driver.fidelity_report();
  ASSERT_EQ(report.designs.size(), 3u);
  // Coarse best three: (2,0)=0.4, (2,1)=1.4, then (1,0) and (3,0) tie at 1.4;
  // the stable order keeps the first told, (1,0).
  EXPECT_EQ(report.designs[0].x, (std::vector<double>{2, 0}));
  EXPECT_TRUE(report.ranking_held);
  for (const auto& d : report.designs) {
    EXPECT_NEAR(d.objective_change, 40 * (0.025 * 0.025 - 0.1 * 0.1), 1e-12);
    ASSERT_TRUE(d.gci.count("f"));
    // Figure minus its resolution-free value is exactly 40 dx^2: p = 2.
    EXPECT_NEAR(d.gci.at("f").observed_order, 2.0, 1e-6);
    EXPECT_NEAR(d.gci.at("f").extrapolated, std::pow(d.x[0] - 2, 2) + d.x[1], 1e-9);
    EXPECT_NEAR(d.gci.at("extra").observed_order, 2.0, 1e-6);  // every figure gets one
  }
}

TEST(MultiFidelity, ReportsARankingThatDidNotHold) {
  // The coarse resolution favours x1 = 4 by a spurious -30 dx; at fine dx,
  // x1 = 2 wins.
  json j = fidelity_study(3);
  j["resolution"]["fidelities"] = {0.1, 0.025};
  StudyDriver driver(parse_study(j));
  run_study(driver, [](const Point& p) {
    const double bias = p.x[0] == 4 ? -30 * p.dx_fraction : 0.0;
    return outcome_of(std::pow(p.x[0] - 2, 2) / 4 + p.x[1] + bias, 1);
  }, 3);
  const auto report = *driver.fidelity_report();
  // Coarse: (4,0) = 1 - 3 = -2, (4,1) = -1, (2,0) = 0. Fine: (2,0) = 0,
  // (4,0) = 1 - 0.75 = 0.25, (4,1) = 1.25.
  ASSERT_EQ(report.designs.size(), 3u);
  EXPECT_EQ(report.designs[0].x, (std::vector<double>{4, 0}));
  EXPECT_EQ(report.designs[2].rank_by_fidelity, (std::vector<int>{3, 1}));
  EXPECT_EQ(report.designs[0].rank_by_fidelity, (std::vector<int>{1, 2}));
  EXPECT_FALSE(report.ranking_held);
  EXPECT_TRUE(report.designs[0].gci.empty());  // two resolutions: no GCI
}
