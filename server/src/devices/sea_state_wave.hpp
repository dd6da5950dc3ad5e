#pragma once
// The regular wave of a study's sea state, as the devices' "wave" section
// reads it, and the flap and "waves" section that make it. The OWC and
// overtopping tanks generate regular waves only.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "wecopt/solver/error.hpp"

namespace wecopt::server {

inline nlohmann::json regular_wave(const nlohmann::json& sea_state, const char* device) {
  if (sea_state.value("kind", "") != "regular")
    throw CaseError({{"/sea_states", std::string("device ") + device +
                                         " generates regular waves only: each sea state needs kind "
                                         "\"regular\" with H and T"}});
  return {{"H", sea_state.at("H")}, {"T", sea_state.at("T")}};
}

// "owc w=2.7 y=4.1": a design's variables as a person writes them (a
// snapped 2.7 is 2.6999999999999997 to the last digit).
inline std::string design_name(const char* kind, const nlohmann::json& variables) {
  std::string name = kind;
  for (const auto& [key, value] : variables.items()) {
    if (!value.is_number()) {
      name += " " + key + "=" + value.dump();
      continue;
    }
    char v[32];
    std::snprintf(v, sizeof v, "%.6g", value.get<double>());
    name += " " + key + "=" + v;
  }
  return name;
}

// Splits a study's fixed parameters into the case's top-level fields (run
// length, output, numerics such as the c0 rule) and the device section, and lays the variables over
// the device section. `depth` is the device's default water depth.
struct DeviceCaseParts {
  nlohmann::json top = nlohmann::json::object();
  nlohmann::json device = nlohmann::json::object();
  nlohmann::json waves = nlohmann::json::object();
  double depth = 0;
};

// The thesis ran chapter 5's OWC validation at d/20 (5 particles in
// H = 2.5 m) and chapter 4's flume at d/60 (7.3 in H = 0.1 m), below the
// waves section's default of 8 particles per wave height.
constexpr double device_min_particles_per_height = 4;

inline DeviceCaseParts split_fixed(const nlohmann::json& fixed, const nlohmann::json& variables,
                                   double default_depth) {
  DeviceCaseParts p;
  for (const auto& [key, value] : fixed.items()) {
    if (key == "end_time" || key == "output_interval" || key == "sample_interval" ||
        key == "write_snapshots" || key == "numerics")
      p.top[key] = value;
    else if (key == "min_particles_per_height")
      p.waves[key] = value;
    else
      p.device[key] = value;
  }
  for (const auto& [key, value] : variables.items()) p.device[key] = value;
  p.depth = p.device.contains("depth") && p.device["depth"].is_number() ? p.device["depth"].get<double>()
                                                                        : default_depth;
  return p;
}

// The case of one design of a regular-wave device: its "device" section of
// kind `kind`, a name that says the design, dx from the depth.
inline nlohmann::json regular_wave_device_case(const char* kind, const nlohmann::json& fixed,
                                               const nlohmann::json& variables, const nlohmann::json& sea_state,
                                               double dx_fraction, double default_depth, double end_time) {
  DeviceCaseParts p = split_fixed(fixed, variables, default_depth);
  p.device["kind"] = kind;
  p.device["wave"] = regular_wave(sea_state, kind);
  // The thesis' tanks: a flap hinged on the bed at x = 0, where the device
  // builds its paddle wall, driven by the waves section.
  if (!p.device.contains("paddle")) p.device["paddle"] = {{"motion", {{"type", "flap"}, {"hinge", {0.0, 0.0}}}}};
  p.waves["regular"] = {{"height", p.device["wave"]["H"]}, {"period", p.device["wave"]["T"]}};
  if (!p.waves.contains("min_particles_per_height"))
    p.waves["min_particles_per_height"] = device_min_particles_per_height;
  const double dx = dx_fraction * p.depth;
  std::string name = design_name(kind, variables);
  char tail[96];
  std::snprintf(tail, sizeof tail, " H=%.6g T=%.6g dx=%.6g", p.device["wave"]["H"].get<double>(),
                p.device["wave"]["T"].get<double>(), dx);
  nlohmann::json c = {{"name", name + tail}, {"dx", dx}, {"end_time", end_time}, {"write_snapshots", false}};
  c.update(p.top);
  c["device"] = p.device;
  c["waves"] = p.waves;
  return c;
}

}  // namespace wecopt::server
