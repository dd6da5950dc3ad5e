#pragma once
// The quintic spline kernel (2.5) with support radius 3h. q = |r_ij| / h
// (the thesis prints |r|^2 / h, a typo).
#include <numbers>

#include "wecopt/solver/vec2.hpp"

namespace wecopt {

class KernelQuintic {
 public:
  explicit KernelQuintic(real h)
      : h_(h), inv_h_(1 / h), alpha_d_(7.0 / (478.0 * std::numbers::pi * h * h)) {}

  real h() const { return h_; }
  real support() const { return 3 * h_; }

  // Branch-free: each piece is max(0, k - q)^n, so every term vanishes past
  // its own radius and the loops over neighbours vectorise. The same sums
  // as the piecewise form of (2.5), term for term.
  real value(real r) const {  // (2.5)
    const real q = r * inv_h_;
    const real a = max0(3 - q), b = max0(2 - q), c = max0(1 - q);
    return alpha_d_ * (pow5(a) - 6 * pow5(b) + 15 * pow5(c));
  }

  // dW/dr (negative inside the support, zero at r = 0 and past 3h).
  real derivative(real r) const {
    const real q = r * inv_h_;
    const real a = max0(3 - q), b = max0(2 - q), c = max0(1 - q);
    return alpha_d_ * inv_h_ * (-5 * pow4(a) + 30 * pow4(b) - 75 * pow4(c));
  }

  // (dW/dr) / r, finite at r = 0 (where it is 0 by symmetry): the factor
  // f_ij of grad_i W_ij = f_ij r_ij.
  real derivative_over_r(real r) const { return derivative(r) / (r > min_r_ ? r : min_r_); }

  // grad_i W_ij for r_ij = r_i - r_j with |r_ij| = r > 0.
  Vec2 gradient(Vec2 rij, real r) const { return rij * (derivative(r) / r); }

 private:
  static real max0(real a) { return a > 0 ? a : 0; }
  static real pow4(real a) { const real a2 = a * a; return a2 * a2; }
  static real pow5(real a) { return pow4(a) * a; }
  real h_, inv_h_, alpha_d_, min_r_ = 1e-9 * h_;
};

}  // namespace wecopt
