#pragma once
// The devices' monitors: what they watch, and the factories a device
// section adds to Case::monitors.
#include <memory>

#include <nlohmann/json.hpp>

#include "wecopt/devices/analysis_window.hpp"
#include "wecopt/devices/pneumatic_power.hpp"
#include "wecopt/solver/monitor.hpp"

namespace wecopt::devices {

// The OWC chamber: free-surface elevation (the mean of three stations at
// the chamber's quarter points, relative to t = 0), the mean vertical
// velocity v(t) of the free-surface particles inside the chamber above the
// lip (the topmost particle of each dx-wide column), air flux q = w v,
// pressure (5.4) and pneumatic power p q.
struct OwcChamberWatch {
  double chamber_start_x = 0, chamber_end_x = 0;  // chamber-side face of the front wall, back wall
  double lip_z = 0;
  PneumaticModel pneumatics;
  double incident_power = 0;  // (5.6), W/m
  AnalysisWindow window;
  nlohmann::json wave;        // H, T, d: recorded with the inputs
};
std::shared_ptr<Monitor> make_owc_chamber_monitor(const OwcChamberWatch& watch);

// Mean |omega*| = |omega| sqrt(lambda / g) over the fluid particles in the
// region around the front wall (D1 seaward, D2 landward, below SWL + H).
struct VorticityRegionWatch {
  double x_min = 0, x_max = 0, z_max = 0;
  double wavelength = 0, g = 9.81;
  double particle_area = 0;  // dx^2, for the area integral of |omega*|
  AnalysisWindow window;
};
std::shared_ptr<Monitor> make_vorticity_region_monitor(const VorticityRegionWatch& watch);

// The water behind the crest: volume per metre of width of the fluid
// particles in the reservoir (each carries dx^2 at rest), i.e. what has
// overtopped so far.
struct ReservoirWatch {
  double crest_back_x = 0;
  double wave_height = 0, crest_freeboard = 0, alpha_degrees = 0, g = 9.81;
  AnalysisWindow window;
};
std::shared_ptr<Monitor> make_reservoir_monitor(const ReservoirWatch& watch);

}  // namespace wecopt::devices
