#include "wecopt/waves/breaking_limit.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

using namespace wecopt::waves;

TEST(BreakingLimit, MicheTendsToItsDeepWaterValue) {
  EXPECT_NEAR(miche_breaking_steepness(20.0), 0.142, 1e-15);
  EXPECT_NEAR(miche_breaking_steepness(0.1), 0.142 * std::tanh(0.1), 1e-15);
  EXPECT_LT(miche_breaking_steepness(50.0), deep_water_breaking_steepness);
}

TEST(BreakingLimit, Table31SteepnessCases) {
  // lambda = d = 0.5 m (section 3.2): H/lambda = 1/10 and 1/8 are allowed;
  // 1/6 is refused; 1/7 = 0.1429 lies just above Miche's 0.1420 there.
  EXPECT_FALSE(breaking_violation(0.05, 0.5, 0.5));
  EXPECT_FALSE(breaking_violation(0.5 / 8, 0.5, 0.5));
  const auto steep = breaking_violation(0.5 / 6, 0.5, 0.5);
  ASSERT_TRUE(steep);
  EXPECT_NE(steep->find("Miche"), std::string::npos);
  EXPECT_NE(steep->find("must be <="), std::string::npos);
  EXPECT_TRUE(breaking_violation(0.5 / 7, 0.5, 0.5));
}

TEST(BreakingLimit, ShallowWaterIsStricter) {
  // d = 0.1 m, lambda = 2 m: kd = 0.314, limit 0.142 tanh(0.314) = 0.0432,
  // so H = 0.08 m (H/lambda = 0.04) passes and H = 0.1 m does not.
  EXPECT_FALSE(breaking_violation(0.08, 2.0, 0.1));
  EXPECT_TRUE(breaking_violation(0.10, 2.0, 0.1));
  EXPECT_THROW(breaking_violation(-0.1, 2.0, 0.1), std::invalid_argument);
}
