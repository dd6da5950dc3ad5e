#pragma once
// Wave energy density (3.2) in a window of one wavelength centred on a
// gauge, per metre of tank (J/m^2): the kinetic energy of the fluid
// particles in the window, and the potential energy of its water above and
// below the still-water level, rho g <(eta - z_swl)^2> / 2 over the window,
// from the free surface. The thesis' 1/T is read as the mean over whole
// periods, which `wecopt analyze` takes after the spin-up.
//
// Why not (3.2)'s particle sum m g z - (m g z)^(0) as printed: the wave's
// potential energy is a part in 400 of the still column's (3 J/m^2 against
// rho g d^2 / 2 = 1,226 J/m^2 at Table 3.1's lambda = 0.5 m), and the sum
// follows every slow change of the weakly compressible water beneath it.
// Taken per particle (each particle's own height at t = 0, or after the
// lattice has settled) it read -66 J/m^2 by t = 11 s in that tank, growing
// all the time: the tank circulates (the surface drifts toward the beach,
// the water returns along the bed) and fills the window with particles
// that started higher. Taken for the window as a control volume it read
// -4.8 J/m^2: the window's mean density rose from 1017.3 to 1019.4 kg/m^3
// and the column sank with it. For incompressible water both sums equal
// rho g integral (eta - z_swl)^2 / 2 dx, which this takes directly.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "wecopt/solver/monitor.hpp"

namespace wecopt {

struct EnergyWindow {
  std::string name;
  double x_center = 0;
  double width = 0;  // one wavelength by default
};

// `target` is the generated wave as the waves section read it; it goes into
// the figures so that analysis needs nothing but the run's outputs.
std::shared_ptr<Monitor> make_wave_energy_monitor(const EnergyWindow& window, const nlohmann::json& target);

}  // namespace wecopt
