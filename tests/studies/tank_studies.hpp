#pragma once
// Studies of the calm-tank device for the engine tests: each case is a
// tank of 0.2-0.3 m of water at dx = depth / 20 (a few hundred particles)
// run for 0.05 s, so a study of a dozen cases takes seconds.
#include <string>

#include <nlohmann/json.hpp>

#include "test_server.hpp"

namespace wecopt::server::test {

inline nlohmann::json tank_study(const std::string& name, nlohmann::json variables, nlohmann::json method,
                                 double end_time = 0.05) {
  return {{"name", name},
          {"device", "tank"},
          {"fixed", {{"end_time", end_time}, {"length", 0.2}}},
          {"sea_states", {{{"kind", "regular"}, {"H", 0.01}, {"T", 1.0}}}},
          {"variables", std::move(variables)},
          {"objective", {{"figure", "bottom_pressure"}, {"sense", "maximise"}}},
          {"resolution", {{"dx", 0.05}}},
          {"method", std::move(method)}};
}

// depth 0.2, 0.25, 0.3 m x length 0.2, 0.3 m: six cases.
inline nlohmann::json tank_grid(const std::string& name = "tank grid", double end_time = 0.05) {
  nlohmann::json s = tank_study(name,
                                {{{"name", "depth"}, {"levels", {0.2, 0.25, 0.3}}},
                                 {{"name", "length"}, {"levels", {0.2, 0.3}}}},
                                {{"kind", "grid"}}, end_time);
  s["fixed"].erase("length");
  return s;
}

inline nlohmann::json study_view(httplib::Client& c, std::int64_t id) {
  return get_json(c, "/api/v1/studies/" + std::to_string(id));
}

// The engine has stopped driving the study (finished or cancelled) and no
// case is queued or running.
inline bool driver_done(const nlohmann::json& s) {
  return s.is_object() && s.value("driver_state", "running") != "running" &&
         s["counts"]["queued"] == 0 && s["counts"]["running"] == 0;
}

}  // namespace wecopt::server::test
