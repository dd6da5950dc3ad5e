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

  real value(real r) const {  // (2.5)
    const real q = r * inv_h_;
    if (q >= 3) return 0;
    const real a = 3 - q, b = 2 - q, c = 1 - q;
    real w = pow5(a);
    if (q < 2) w -= 6 * pow5(b);
    if (q < 1) w += 15 * pow5(c);
    return alpha_d_ * w;
  }

  // dW/dr (negative inside the support).
  real derivative(real r) const {
    const real q = r * inv_h_;
    if (q >= 3) return 0;
    const real a = 3 - q, b = 2 - q, c = 1 - q;
    real d = -5 * pow4(a);
    if (q < 2) d += 30 * pow4(b);
    if (q < 1) d -= 75 * pow4(c);
    return alpha_d_ * inv_h_ * d;
  }

  // grad_i W_ij for r_ij = r_i - r_j with |r_ij| = r > 0.
  Vec2 gradient(Vec2 rij, real r) const { return rij * (derivative(r) / r); }

 private:
  static real pow4(real a) { const real a2 = a * a; return a2 * a2; }
  static real pow5(real a) { return pow4(a) * a; }
  real h_, inv_h_, alpha_d_;
};

}  // namespace wecopt
