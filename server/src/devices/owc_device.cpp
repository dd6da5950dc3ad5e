// The chapter 5 OWC tank as a device of the study engine: a study's
// variables (w, y, A1..B3, or any other key of the "device" section) and
// fixed parameters go into the case's "device" section, the sea state into
// its "wave". docs/devices.md lists the section's fields.
#include <cstdio>

#include "../builtin_devices.hpp"
#include "sea_state_wave.hpp"

namespace wecopt::server {
namespace {

constexpr double owc_default_depth = 10.0;  // m, Fig. 5.2

nlohmann::json build_owc_case(const nlohmann::json& fixed, const nlohmann::json& variables,
                              const nlohmann::json& sea_state, double dx_fraction) {
  DeviceCaseParts p = split_fixed(fixed, variables, owc_default_depth);
  p.device["kind"] = "owc";
  p.device["wave"] = regular_wave(sea_state, "owc");
  const double dx = dx_fraction * p.depth;
  std::string name = "owc";
  for (const auto& [key, value] : variables.items()) name += " " + key + "=" + value.dump();
  char tail[96];
  std::snprintf(tail, sizeof tail, " H=%.6g T=%.6g dx=%.6g", p.device["wave"]["H"].get<double>(),
                p.device["wave"]["T"].get<double>(), dx);
  nlohmann::json c = {{"name", name + tail}, {"dx", dx}, {"end_time", 150.0}, {"write_snapshots", false}};
  c.update(p.top);
  c["device"] = p.device;
  return c;
}

}  // namespace

DeviceBuilder owc_device() {
  DeviceBuilder d;
  d.kind = "owc";
  d.summary = "oscillating water column, chapter 5 (fixed: end_time s (150), any \"device\" field)";
  d.variables = {{"w", 0.5, 20.0, "m"},  {"y", 0.0, 9.0, "m"},  {"A1", 0.0, 5.0, "m"}, {"B1", 0.0, 5.0, "m"},
                 {"A2", 0.0, 5.0, "m"}, {"B2", 0.0, 5.0, "m"}, {"A3", 0.0, 5.0, "m"}, {"B3", 0.0, 5.0, "m"}};
  d.figures = {{"EEI", "%"}, {"vorticity", "1"}, {"mean_power", "W/m"}};
  d.build_case = build_owc_case;
  d.read_figures = figures_from_results({{"EEI", "owc_chamber.EEI"},
                                         {"vorticity", "owc_vorticity.time_mean_abs_omega_star"},
                                         {"mean_power", "owc_chamber.mean_pneumatic_power_w_per_m"}});
  return d;
}

}  // namespace wecopt::server
