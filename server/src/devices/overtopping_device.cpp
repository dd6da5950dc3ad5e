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
  DeviceCaseParts p = split_fixed(fixed, variables, flume_default_depth);
  p.device["kind"] = "overtopping";
  p.device["wave"] = regular_wave(sea_state, "overtopping");
  const double dx = dx_fraction * p.depth;
  std::string name = "overtopping";
  for (const auto& [key, value] : variables.items()) name += " " + key + "=" + value.dump();
  char tail[96];
  std::snprintf(tail, sizeof tail, " H=%.6g T=%.6g dx=%.6g", p.device["wave"]["H"].get<double>(),
                p.device["wave"]["T"].get<double>(), dx);
  nlohmann::json c = {{"name", name + tail}, {"dx", dx}, {"end_time", 20.0}, {"write_snapshots", false}};
  c.update(p.top);
  c["device"] = p.device;
  return c;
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
