#pragma once
// The regular wave of a study's sea state, as the devices' "wave" section
// reads it. The OWC and overtopping tanks generate regular waves only.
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

// Splits a study's fixed parameters into the case's top-level fields (run
// length and output) and the device section, and lays the variables over
// the device section. `depth` is the device's default water depth.
struct DeviceCaseParts {
  nlohmann::json top = nlohmann::json::object();
  nlohmann::json device = nlohmann::json::object();
  double depth = 0;
};

inline DeviceCaseParts split_fixed(const nlohmann::json& fixed, const nlohmann::json& variables,
                                   double default_depth) {
  DeviceCaseParts p;
  for (const auto& [key, value] : fixed.items()) {
    if (key == "end_time" || key == "output_interval" || key == "sample_interval" ||
        key == "write_snapshots")
      p.top[key] = value;
    else
      p.device[key] = value;
  }
  for (const auto& [key, value] : variables.items()) p.device[key] = value;
  p.depth = p.device.contains("depth") && p.device["depth"].is_number() ? p.device["depth"].get<double>()
                                                                        : default_depth;
  return p;
}

}  // namespace wecopt::server
