#pragma once
// Tait equation of state (2.3) and its inverse.
#include <algorithm>
#include <cmath>

namespace wecopt {

struct TaitEquationOfState {
  double rho0, c0, gamma, B;  // B = rho0 c0^2 / gamma
  TaitEquationOfState(double rho0_, double c0_, double gamma_)
      : rho0(rho0_), c0(c0_), gamma(gamma_), B(rho0_ * c0_ * c0_ / gamma_) {}
  double pressure(double rho) const { return B * (std::pow(rho / rho0, gamma) - 1); }  // (2.3)
  // The inverse, guarded against pressures below -B (no real density).
  double density(double p) const { return rho0 * std::pow(std::max(1 + p / B, 1e-6), 1 / gamma); }
};

}  // namespace wecopt
