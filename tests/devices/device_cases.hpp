#pragma once
// Device cases for the tests: the thesis' tanks with their defaults, and
// the parameters a test changes laid over them.
#include <nlohmann/json.hpp>

#include "wecopt/devices/register_devices.hpp"
#include "wecopt/solver/case.hpp"
#include "wecopt/solver/error.hpp"
#include "wecopt/solver/wave_tank.hpp"

inline nlohmann::json owc_case_json(double dx, const nlohmann::json& device = nlohmann::json::object(),
                                    double end_time = 1.0) {
  nlohmann::json d = {{"kind", "owc"}, {"wave", {{"H", 2.5}, {"T", 8.0}}}};
  d.update(device);
  return {{"name", "owc_test"}, {"dx", dx}, {"end_time", end_time}, {"write_snapshots", false}, {"device", d}};
}

inline nlohmann::json overtopping_case_json(double dx, const nlohmann::json& device = nlohmann::json::object(),
                                            double end_time = 1.0) {
  nlohmann::json d = {{"kind", "overtopping"}, {"wave", {{"H", 0.1}, {"T", 0.8}}}};
  d.update(device);
  return {{"name", "overtopping_test"}, {"dx", dx}, {"end_time", end_time}, {"write_snapshots", false}, {"device", d}};
}

// The flap and the "waves" section drive the devices' paddles.
inline wecopt::Case parse_device_case(const nlohmann::json& j) {
  wecopt::register_wave_tank();
  wecopt::devices::register_devices();
  return wecopt::parse_case(j);
}

// The errors a case is refused with (empty when it parses).
inline std::vector<wecopt::FieldError> device_case_errors(const nlohmann::json& j) {
  try {
    parse_device_case(j);
  } catch (const wecopt::CaseError& e) {
    return e.errors();
  }
  return {};
}
