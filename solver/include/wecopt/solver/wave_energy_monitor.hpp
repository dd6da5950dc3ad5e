#pragma once
// Wave energy density (3.2) from the particles: the kinetic energy and the
// potential energy relative to each particle's own height in still water,
// summed over the fluid particles in a window of one wavelength centred on
// a gauge, per metre of tank (J/m^2). The thesis' 1/T is read as the mean
// over whole periods, which `wecopt analyze` takes after the spin-up.
//
// (3.2) takes the still-water heights at t = 0. The initial lattice
// settles by a fraction of dx in the first moments (measured: the mean
// height of a 0.5 m column drops 8 mm at dx = 0.0125 m), which shifts the
// potential energy by rho g d (mean drop), more than the wave's own
// energy. So the heights are taken at `reference_time` instead: after the
// settling and before the waves reach the window.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "wecopt/solver/monitor.hpp"

namespace wecopt {

struct EnergyWindow {
  std::string name;
  double x_center = 0;
  double width = 0;  // one wavelength by default
  double reference_time = 0;  // s: still-water heights are taken here
};

// `target` is the generated wave as the waves section read it; it goes into
// the figures so that analysis needs nothing but the run's outputs.
std::shared_ptr<Monitor> make_wave_energy_monitor(const EnergyWindow& window, const nlohmann::json& target);

}  // namespace wecopt
