#pragma once
// Energy and energy flux of regular waves, per metre of crest.
#include "wecopt/waves/dispersion.hpp"
#include "wecopt/waves/physical_constants.hpp"

namespace wecopt::waves {

// Mean energy density E = rho g H^2 / 8 (J/m^2), linear theory. This is
// Table 3.1's E_T: with rho = 1000 kg/m^3, g = 9.81 m/s^2 it gives
// 3.0656 J/m^2 for H = 0.05 m against the table's 3.0654.
double energy_density(double height, double rho = water_density, double g = standard_gravity);

// Wave power per metre of crest, J = 1/16 rho g H^2 (w/k)(1 + 2kd/sinh 2kd),
// (6.9) (Falnes & Kurniawan 2020); this is E c_g.
double wave_power_per_metre(const RegularWave& wave, double rho = water_density);

// The incident wave power the thesis uses for a Stokes second-order wave,
// (5.6): (6.9) times (1 + 9/64 H^2 / (k^4 d^6)), as printed in the thesis
// (its reference [19]).
double stokes_incident_power(const RegularWave& wave, double rho = water_density);

}  // namespace wecopt::waves
