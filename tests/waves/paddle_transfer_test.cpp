#include "wecopt/waves/paddle_transfer.hpp"

#include <cmath>

#include <gtest/gtest.h>

using namespace wecopt::waves;

namespace {
// Dean & Dalrymple (1991) eqs. 6.14 and 6.15 written out directly, an
// independent evaluation of the stable forms in paddle_transfer.cpp.
double dean_dalrymple_piston(double kh) {
  return 4 * std::sinh(kh) * std::sinh(kh) / (std::sinh(2 * kh) + 2 * kh);
}
double dean_dalrymple_flap(double kh) {
  return 4 * std::sinh(kh) / kh * (kh * std::sinh(kh) - std::cosh(kh) + 1) /
         (std::sinh(2 * kh) + 2 * kh);
}
}  // namespace

TEST(PaddleTransfer, MatchesDeanDalrympleCurves) {
  for (double kd : {0.1, 0.5, 1.0, 2.0, 3.0, 6.283}) {
    EXPECT_NEAR(piston_stroke_ratio(kd) / dean_dalrymple_piston(kd), 1.0, 1e-12) << kd;
    EXPECT_NEAR(flap_stroke_ratio(kd) / dean_dalrymple_flap(kd), 1.0, 1e-12) << kd;
  }
}

TEST(PaddleTransfer, PistonLimits) {
  // Deep water: H/S -> 2 (tanh -> 1, kd sech^2 -> 0); at kd = 20 the
  // remainder is 8e-16.
  EXPECT_NEAR(piston_stroke_ratio(20.0), 2.0, 1e-14);
  EXPECT_NEAR(piston_stroke_ratio(400.0), 2.0, 1e-14);  // no overflow
  // Shallow water: H/S = kd (1 + O(kd^2)); kd = 1e-3, tolerance 1e-6.
  EXPECT_NEAR(piston_stroke_ratio(1e-3) / 1e-3, 1.0, 1e-6);
}

TEST(PaddleTransfer, FlapLimits) {
  // Deep water: H/S = 2 (kd - 1) / kd up to exponentially small terms, so
  // it tends to 2 slowly; at kd = 40 the remainder is below 1e-15.
  EXPECT_NEAR(flap_stroke_ratio(40.0), 2.0 * 39.0 / 40.0, 1e-14);
  EXPECT_NEAR(flap_stroke_ratio(1e4), 2.0, 2.1e-4);
  // Shallow water: H/S = kd/2 (1 + O(kd^2)); kd = 1e-3, tolerance 1e-6
  // (the subtraction kd tanh - 1 + sech loses 1e-10 of precision there).
  EXPECT_NEAR(flap_stroke_ratio(1e-3) / 0.5e-3, 1.0, 1e-6);
}

TEST(PaddleTransfer, HalfStrokeOf215IsHalfTheFullStrokeOf219) {
  // Physics notes: s of (2.15) is the half stroke, S of (2.19) is 2s; and
  // (2.21)/(2.22) use the same half strokes. Tolerance 1e-12 relative.
  const double H = 0.05;
  for (double kd : {0.2, 1.0, 2.5, 6.283}) {
    const double full_flap = H / flap_stroke_ratio(kd);
    EXPECT_NEAR(flap_half_stroke(H, kd) / (full_flap / 2), 1.0, 1e-12) << kd;
    EXPECT_NEAR(flap_component_amplitude(H, kd) / (full_flap / 2), 1.0, 1e-12) << kd;
    const double full_piston = H / piston_stroke_ratio(kd);
    EXPECT_NEAR(piston_component_amplitude(H, kd) / (full_piston / 2), 1.0, 1e-12) << kd;
  }
}

TEST(PaddleTransfer, RejectsZeroDepth) {
  EXPECT_THROW(flap_stroke_ratio(0.0), std::invalid_argument);
  EXPECT_THROW(piston_stroke_ratio(-1.0), std::invalid_argument);
}
