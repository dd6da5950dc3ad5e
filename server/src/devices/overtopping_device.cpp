// The chapter 4 overtopping flume as a device of the study engine: the
// ramp slope alpha (or any other key of the "device" section) and the
// fixed parameters go into the case's "device" section, the sea state
// into its "wave".
#include <cstdio>

#include "../builtin_devices.hpp"
#include "sea_state_wave.hpp"

namespace wecopt::server {
namespace {

constexpr double flume_default_depth = 0.82;  // m, at the flap

nlohmann::json build_overtopping_case(const nlohmann::json& fixed, const nlohmann::json& variables,
                                      const nlohmann::json& sea_state, double dx_fraction) {
  return regular_wave_device_case("overtopping", fixed, variables, sea_state, dx_fraction, flume_default_depth, 20.0);
}

}  // namespace

DeviceBuilder overtopping_device() {
  DeviceBuilder d;
  d.kind = "overtopping";
  d.summary = "overtopping ramp and reservoir, chapter 4 (fixed: end_time s (20), any \"device\" field)";
  d.variables = {{"alpha", 20.0, 90.0, "degrees"}};
  d.figures = {{"q", "m^2/s"}, {"q_star", "1"}};
  d.build_case = build_overtopping_case;
  d.read_figures = figures_from_results(
      {{"q", "overtopping.mean_rate_m2_per_s"}, {"q_star", "overtopping.dimensionless_rate"}});
  return d;
}

}  // namespace wecopt::server
