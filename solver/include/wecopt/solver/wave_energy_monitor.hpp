#pragma once
// Wave energy density (3.2) from the particles: the kinetic energy and the
// potential energy relative to each particle's position at t = 0, summed
// over the fluid particles in a window of one wavelength centred on a
// gauge, per metre of tank (J/m^2). The thesis' 1/T is read as the mean
// over whole periods, which `wecopt analyze` takes after the spin-up.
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
