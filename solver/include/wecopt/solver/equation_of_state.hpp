#pragma once
// Tait equation of state (2.3) and its inverse.
#include <algorithm>
#include <cmath>

namespace wecopt {

struct TaitEquationOfState {
  double rho0, c0, gamma, B;  // B = rho0 c0^2 / gamma
  TaitEquationOfState(double rho0_, double c0_, double gamma_)
      : rho0(rho0_), c0(c0_), gamma(gamma_), B(rho0_ * c0_ * c0_ / gamma_) {}
  double pressure(double rho) const {  // (2.3)
    const double x = rho / rho0;
    if (gamma == 7) {  // the thesis' exponent: four products instead of a pow call
      const double x2 = x * x, x4 = x2 * x2;
      return B * (x4 * x2 * x - 1);
    }
    return B * (std::pow(x, gamma) - 1);
  }
  // The inverse, guarded against pressures below -B (no real density).
  double density(double p) const { return rho0 * std::pow(std::max(1 + p / B, 1e-6), 1 / gamma); }
};

}  // namespace wecopt
