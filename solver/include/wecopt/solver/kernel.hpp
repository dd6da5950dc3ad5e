#pragma once
// The quintic spline kernel (2.5) with support radius 3h. q = |r_ij| / h
// (the thesis prints |r|^2 / h, a typo).
#include <numbers>
#include <type_traits>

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
  // as the piecewise form of (2.5), term for term. T is double, or float in
  // the pair sweeps of numerics.pair_precision = "float" (8 lanes, not 4).
  template <class T = real>
  T value(std::type_identity_t<T> r) const {  // (2.5)
    const T q = r * T(inv_h_);
    const T a = max0(T(3) - q), b = max0(T(2) - q), c = max0(T(1) - q);
    return T(alpha_d_) * (pow5(a) - T(6) * pow5(b) + T(15) * pow5(c));
  }

  // dW/dr (negative inside the support, zero at r = 0 and past 3h).
  template <class T = real>
  T derivative(std::type_identity_t<T> r) const {
    const T q = r * T(inv_h_);
    const T a = max0(T(3) - q), b = max0(T(2) - q), c = max0(T(1) - q);
    return T(alpha_d_ * inv_h_) * (T(-5) * pow4(a) + T(30) * pow4(b) - T(75) * pow4(c));
  }

  // (dW/dr) / r, finite at r = 0 (where it is 0 by symmetry): the factor
  // f_ij of grad_i W_ij = f_ij r_ij.
  template <class T = real>
  T derivative_over_r(std::type_identity_t<T> r) const { return derivative<T>(r) / safe_r<T>(r); }
  // The r that derivative_over_r divides by.
  template <class T = real>
  T safe_r(std::type_identity_t<T> r) const { return r > T(min_r_) ? r : T(min_r_); }

  // grad_i W_ij for r_ij = r_i - r_j with |r_ij| = r > 0.
  Vec2 gradient(Vec2 rij, real r) const { return rij * (derivative(r) / r); }

 private:
  template <class T>
  static T max0(T a) { return a > T(0) ? a : T(0); }
  template <class T>
  static T pow4(T a) { const T a2 = a * a; return a2 * a2; }
  template <class T>
  static T pow5(T a) { return pow4(a) * a; }
  real h_, inv_h_, alpha_d_, min_r_ = 1e-9 * h_;
};

}  // namespace wecopt
