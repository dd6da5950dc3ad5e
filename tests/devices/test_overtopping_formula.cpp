// Table 4.1's choice among (4.1)-(4.4), on values worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "wecopt/devices/overtopping_formula.hpp"

using namespace wecopt::devices;

TEST(OvertoppingFormula, EquationsAsPrinted) {
  EXPECT_NEAR(overtopping_eq_4_1(1.0), 0.2 * std::exp(-2.6), 1e-15);                     // 0.0148547
  EXPECT_NEAR(overtopping_eq_4_2(1.0, 1.0), 0.095 * std::exp(-2.37), 1e-15);             // 0.0088807
  EXPECT_NEAR(overtopping_eq_4_3(1.0, 0.2), 0.2 * std::exp(-0.662), 1e-15);              // 0.1031637
  EXPECT_NEAR(overtopping_eq_4_4(0.2), 0.11 * std::exp(-0.37), 1e-15);                   // 0.0759808
}

TEST(OvertoppingFormula, TableSelectsByRowAndColumn) {
  // Low freeboard (Rc/H <= 0.8): steep (4.3), transition min(4.3, 4.4), mild (4.4).
  auto p = predicted_overtopping(1.0, 0.2);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->equation, "4.3");
  EXPECT_NEAR(p->dimensionless_rate, 0.10316373, 1e-8);
  p = predicted_overtopping(2.0, 0.2);
  EXPECT_EQ(p->equation, "4.4");
  EXPECT_NEAR(p->dimensionless_rate, 0.07598078, 1e-8);
  // cot = 1.6: (4.3) gives 0.2 exp((2.512 - 4.88) 0.2) = 0.1245513, (4.4) 0.0759808.
  p = predicted_overtopping(1.6, 0.2);
  EXPECT_EQ(p->equation, "min(4.3, 4.4)");
  EXPECT_NEAR(p->dimensionless_rate, 0.07598078, 1e-8);
  // High freeboard (0.8 < Rc/H <= 2): steep (4.2), transition min(4.2, 4.1), mild (4.1).
  p = predicted_overtopping(1.0, 1.0);
  EXPECT_EQ(p->equation, "4.2");
  EXPECT_NEAR(p->dimensionless_rate, 0.00888067, 1e-8);
  p = predicted_overtopping(2.0, 1.0);
  EXPECT_EQ(p->equation, "4.1");
  EXPECT_NEAR(p->dimensionless_rate, 0.01485472, 1e-8);
  // cot = 1.5: (4.2) = 0.1115 exp(-1.83) = 0.0178861 > (4.1) = 0.0148547.
  p = predicted_overtopping(1.5, 1.0);
  EXPECT_EQ(p->equation, "min(4.2, 4.1)");
  EXPECT_NEAR(p->dimensionless_rate, 0.01485472, 1e-8);
}

TEST(OvertoppingFormula, BoundariesBelongToTheClosedIntervals) {
  EXPECT_EQ(predicted_overtopping(1.43, 0.2)->equation, "4.3");
  EXPECT_EQ(predicted_overtopping(1.73, 0.2)->equation, "4.4");
  EXPECT_EQ(predicted_overtopping(1.0, 0.8)->equation, "4.3");
  EXPECT_EQ(predicted_overtopping(1.0, 0.81)->equation, "4.2");
  EXPECT_EQ(predicted_overtopping(0.0, 0.0)->equation, "4.3");
  EXPECT_FALSE(predicted_overtopping(2.76, 0.2));
  EXPECT_FALSE(predicted_overtopping(1.0, 2.01));
  EXPECT_FALSE(predicted_overtopping(1.0, -0.01));
}

TEST(OvertoppingFormula, ThesisSlopes) {
  // Rc/H = 0.2 (chapter 4): 30 deg has cot = 1.732 >= 1.73, the mild column.
  EXPECT_EQ(predicted_overtopping(1 / std::tan(30 * M_PI / 180), 0.2)->equation, "4.4");
  EXPECT_NEAR(predicted_overtopping(1 / std::tan(45 * M_PI / 180), 0.2)->dimensionless_rate, 0.10316373, 1e-8);
  EXPECT_NEAR(predicted_overtopping(1 / std::tan(60 * M_PI / 180), 0.2)->dimensionless_rate, 0.09034226, 1e-8);
}
