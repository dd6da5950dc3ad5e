#pragma once
// The OWC's pneumatic model of chapter 5 (5.1)-(5.7): the air flux the
// chamber's free surface drives through a turbine with a quadratic
// pressure-flow law. The pressure is not fed back into the water (the
// thesis' choice, kept as the default).
#include <vector>

#include "wecopt/devices/analysis_window.hpp"

namespace wecopt::devices {

struct PneumaticModel {
  double chamber_length = 0;   // w, m
  double damping = 1.0;        // B*, dimensionless
  double air_density = 1.225;  // rho_air, kg/m^3

  // k_dm = B* sqrt(rho_air) / w  (5.5)
  double damping_term() const;
  // q = w v, air volume flux per metre of width (5.3)
  double air_flux(double surface_velocity) const { return chamber_length * surface_velocity; }
  // p_air = sign(q) (k_dm q)^2  (5.4); q = 0 gives 0
  double pressure(double air_flux) const;
  // Instantaneous pneumatic power per metre of width, p_air q.
  double power(double surface_velocity) const;
};

// Mean pneumatic power (5.2), P_owc = (1/T_s) int p_air q dt, from the
// chamber surface velocity record v(t) over the window.
double mean_pneumatic_power(const PneumaticModel& m, const std::vector<double>& t, const std::vector<double>& v,
                            AnalysisWindow window);

// EEI (5.7) = 100 rho_air w B*^2 int |v|^3 dt / (T_s P_i), with P_i the
// incident wave power per metre (5.6). Equal to 100 P_owc / P_i (5.1) with
// the chamber width b = 1.
double energy_efficiency_index(const PneumaticModel& m, const std::vector<double>& t, const std::vector<double>& v,
                               AnalysisWindow window, double incident_power);

}  // namespace wecopt::devices
