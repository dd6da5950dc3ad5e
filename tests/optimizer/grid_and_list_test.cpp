// Grid and list methods, main effects, the driver's bookkeeping and the
// weighted mean over sea states.
#include <gtest/gtest.h>

#include "analytic_device.hpp"
#include "wecopt/optimizer/results.hpp"

using namespace wecopt::opt;
using namespace wecopt::opt::testing;
using nlohmann::json;

namespace {

// f = (x1 - 1)^2 + 2 (x2 - 2)^2 on the grid x1 in {0, 1, 2, 3}, x2 in {1, 2, 3}.
json quadratic_grid() {
  json j = study_2d(0, 3, 1, 3);
  j["variables"][0] = {{"name", "x1"}, {"levels", {0, 1, 2, 3}}};
  j["variables"][1] = {{"name", "x2"}, {"min", 1}, {"max", 3}, {"step", 1}};
  j["method"] = {{"kind", "grid"}};
  return j;
}

double quadratic(const std::vector<double>& x) { return std::pow(x[0] - 1, 2) + 2 * std::pow(x[1] - 2, 2); }

}  // namespace

TEST(GridMethod, EvaluatesTheFullFactorialAndFindsItsBest) {
  StudyDriver driver(parse_study(quadratic_grid()));
  run_study(driver, [](const Point& p) { return outcome_of(quadratic(p.x), 1); }, 5);
  ASSERT_TRUE(driver.finished());
  const auto history = driver.history();
  ASSERT_EQ(history.size(), 12u);  // 4 x 3
  ASSERT_TRUE(driver.best());
  EXPECT_EQ(driver.best()->x, (std::vector<double>{1, 2}));
  EXPECT_DOUBLE_EQ(driver.best()->objective, 0.0);
  for (const auto& e : history) EXPECT_DOUBLE_EQ(e.dx_fraction, 0.025);
}

TEST(GridMethod, MainEffectsAreTheMeanObjectivePerLevel) {
  StudyDriver driver(parse_study(quadratic_grid()));
  run_study(driver, [](const Point& p) { return outcome_of(quadratic(p.x), 1); }, 3);
  const auto effects = main_effects(driver.spec(), driver.history());
  ASSERT_EQ(effects.size(), 2u);
  // Expected by hand: mean over x2 in {1,2,3} of 2 (x2-2)^2 is 4/3, so the
  // effect of x1 = (x1-1)^2 + 4/3; mean over x1 of (x1-1)^2 is (1+0+1+4)/4 = 1.5.
  const std::vector<double> x1_effect = {1 + 4.0 / 3, 4.0 / 3, 1 + 4.0 / 3, 4 + 4.0 / 3};
  const std::vector<double> x2_effect = {1.5 + 2, 1.5, 1.5 + 2};
  for (std::size_t l = 0; l < 4; ++l) EXPECT_NEAR(effects[0].mean_objective[l], x1_effect[l], 1e-12);
  for (std::size_t l = 0; l < 3; ++l) EXPECT_NEAR(effects[1].mean_objective[l], x2_effect[l], 1e-12);
  EXPECT_EQ(effects[1].count, (std::vector<std::size_t>{4, 4, 4}));
}

TEST(GridMethod, LeavesOutPointsThatViolateAConstraint) {
  json j = quadratic_grid();
  j["constraints"] = {{{"expr", {{"x1", 1}, {"x2", 1}}}, {"le", 3}}};
  StudyDriver driver(parse_study(j));
  run_study(driver, [](const Point& p) { return outcome_of(quadratic(p.x), 1); }, 4);
  // Pairs with x1 + x2 <= 3: x1=0: x2 in {1,2,3}; x1=1: {1,2}; x1=2: {1}.
  EXPECT_EQ(driver.history().size(), 6u);
  for (const auto& e : driver.history()) EXPECT_LE(e.x[0] + e.x[1], 3.0);
}

TEST(ListMethod, AsksExactlyTheListedDesignsInOrder) {
  json j = study_2d(0, 3, 0, 3, "maximise");
  j["method"] = {{"kind", "list"}, {"points", {{{"x1", 0.5}, {"x2", 1}}, {{"x1", 2}, {"x2", 2}}, {{"x1", 3}, {"x2", 0}}}}};
  StudyDriver driver(parse_study(j));
  const auto points = driver.ask(10);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[1].x, (std::vector<double>{2, 2}));
  EXPECT_TRUE(driver.ask(10).empty());
  EXPECT_FALSE(driver.finished());  // three in flight
  for (const auto& p : points) driver.tell(p.id, outcome_of(p.x[0] + p.x[1], 1));
  EXPECT_TRUE(driver.finished());
  EXPECT_EQ(driver.best()->x, (std::vector<double>{2, 2}));  // maximise: 4 beats 3 and 1.5
}

TEST(StudyDriver, TakesTheWeightedMeanOverSeaStates) {
  json j = study_2d(0, 1, 0, 1);
  j["sea_states"] = {{{"kind", "regular"}, {"H", 2.5}, {"T", 6.0}, {"weight", 1}},
                     {{"kind", "regular"}, {"H", 2.5}, {"T", 10.0}, {"weight", 3}}};
  j["method"] = {{"kind", "list"}, {"points", {{{"x1", 0}, {"x2", 0}}}}};
  StudyDriver driver(parse_study(j));
  const auto p = driver.ask(1).at(0);
  driver.tell(p.id, Outcome::success({{{"f", 2.0}, {"g", 1.0}}, {{"f", 6.0}}}));
  const auto e = driver.history().at(0);
  EXPECT_DOUBLE_EQ(e.objective, (1 * 2.0 + 3 * 6.0) / 4);  // 5
  EXPECT_EQ(e.figures.count("g"), 0u);  // reported at one sea state only: no mean
}

TEST(StudyDriver, RefusesBadTells) {
  json j = study_2d(0, 1, 0, 1);
  j["method"] = {{"kind", "list"}, {"points", {{{"x1", 0}, {"x2", 0}}, {{"x1", 1}, {"x2", 1}}}}};
  StudyDriver driver(parse_study(j));
  const auto points = driver.ask(2);
  EXPECT_THROW(driver.tell(99, outcome_of(1, 1)), std::invalid_argument);
  EXPECT_THROW(driver.tell(points[0].id, outcome_of(1, 2)), std::invalid_argument);  // two sea states
  EXPECT_THROW(driver.tell(points[0].id, Outcome::success({{{"other", 1}}})), std::invalid_argument);
  driver.tell(points[0].id, outcome_of(1, 1));
  EXPECT_THROW(driver.tell(points[0].id, outcome_of(1, 1)), std::invalid_argument);
  driver.tell(points[1].id, Outcome::failure_of("solver diverged"));
  const auto history = driver.history();
  EXPECT_TRUE(history[1].failed);
  EXPECT_EQ(history[1].failure, "solver diverged");
  EXPECT_DOUBLE_EQ(history[1].best_so_far, 1.0);
  const auto convergence = convergence_history(history);
  ASSERT_EQ(convergence.size(), 2u);
  EXPECT_TRUE(std::isnan(convergence[1].objective));
}

TEST(StudyDriver, CancelLeavesAConsistentRecord) {
  StudyDriver driver(parse_study(quadratic_grid()));
  const auto first = driver.ask(4);
  driver.tell(first[0].id, outcome_of(quadratic(first[0].x), 1));
  driver.cancel();
  EXPECT_TRUE(driver.finished());
  EXPECT_TRUE(driver.ask(4).empty());
  EXPECT_EQ(driver.in_flight(), 3u);
  driver.tell(first[2].id, outcome_of(quadratic(first[2].x), 1));  // work done before the cancel is kept
  EXPECT_EQ(driver.history().size(), 2u);
  EXPECT_EQ(driver.in_flight(), 2u);
}
