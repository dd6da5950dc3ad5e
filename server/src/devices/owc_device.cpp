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
  return regular_wave_device_case("owc", fixed, variables, sea_state, dx_fraction, owc_default_depth, 150.0);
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
