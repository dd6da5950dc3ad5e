// The quintic kernel (2.5): normalisation and gradient on a lattice.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "wecopt/solver/kernel.hpp"

using namespace wecopt;

// Integral of W over the plane is 1: radial quadrature, exact to 1e-10.
TEST(KernelQuintic, IntegratesToOneAnalytically) {
  const KernelQuintic k(0.0133);
  const int n = 200000;
  const double dr = k.support() / n;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    sum += 2 * std::numbers::pi * r * k.value(r) * dr;
  }
  EXPECT_NEAR(sum, 1.0, 1e-8);
}

// On a square lattice of spacing dx with h = 1.33 dx, sum_j W_ij dx^2 is 1
// to within 0.5 % (the lattice sum converges fast for a smooth kernel).
TEST(KernelQuintic, LatticeSumIsOne) {
  const double dx = 0.01;
  const KernelQuintic k(1.33 * dx);
  double sum = 0;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) sum += k.value(dx * std::hypot(i, j)) * dx * dx;
  EXPECT_NEAR(sum, 1.0, 5e-3);
}

// The lattice moment sum_j V_j (r_j - r_i) (x) grad_i W_ij is the identity
// (to 0.5 %): what makes the uncorrected gradient consistent in the bulk.
TEST(KernelQuintic, LatticeGradientMomentIsIdentity) {
  const double dx = 0.01;
  const KernelQuintic k(1.33 * dx);
  double a11 = 0, a12 = 0, a22 = 0, gsum_x = 0, gsum_z = 0;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) {
      if (i == 0 && j == 0) continue;
      const Vec2 rij{-i * dx, -j * dx};  // r_i - r_j with r_i at the origin
      const Vec2 g = k.gradient(rij, norm(rij));
      a11 += -rij.x * g.x * dx * dx, a12 += -rij.x * g.z * dx * dx, a22 += -rij.z * g.z * dx * dx;
      gsum_x += g.x, gsum_z += g.z;
    }
  EXPECT_NEAR(a11, 1.0, 5e-3);
  EXPECT_NEAR(a22, 1.0, 5e-3);
  EXPECT_NEAR(a12, 0.0, 1e-12);
  EXPECT_NEAR(gsum_x, 0.0, 1e-9);
  EXPECT_NEAR(gsum_z, 0.0, 1e-9);
}

TEST(KernelQuintic, DerivativeMatchesFiniteDifference) {
  const KernelQuintic k(1.0);
  for (double r : {0.1, 0.7, 1.2, 1.9, 2.4, 2.95}) {
    const double e = 1e-6;
    EXPECT_NEAR(k.derivative(r), (k.value(r + e) - k.value(r - e)) / (2 * e), 1e-6) << "r = " << r;
  }
  EXPECT_EQ(k.value(3.0), 0.0);
  EXPECT_EQ(k.derivative(3.0), 0.0);
}
