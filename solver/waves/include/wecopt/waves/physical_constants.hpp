#pragma once
// The values the thesis uses throughout; every function takes them as
// arguments with these defaults, so a case can override them.

namespace wecopt::waves {

inline constexpr double standard_gravity = 9.81;  // m/s^2
inline constexpr double water_density = 1000.0;   // kg/m^3, rho0 of (2.3)

}  // namespace wecopt::waves
