#pragma once
// A small flap tank in the shape of the thesis' Table 3.1 tank (flap hinged
// at the bottom of x = 0, flat bottom, then a 21.8 degree beach reaching
// the still-water level at x = length), for the tank tests.
#include <nlohmann/json.hpp>

struct TankShape {
  double dx = 0.0125;
  double depth = 0.25;
  double toe = 0.75;  // where the beach starts
  double end_time = 1;
};

inline nlohmann::json flap_tank_json(const TankShape& s, const nlohmann::json& waves) {
  const double slope = 0.4, top = 1.5 * s.depth, dx = s.dx;
  const double length = s.toe + s.depth / slope;
  return {{"name", "tank_test"},
          {"dx", dx},
          {"end_time", s.end_time},
          {"write_snapshots", false},
          {"walls",
           {{{"name", "flap"},
             {"polygon", {{-4 * dx, 0}, {0, 0}, {0, top}, {-4 * dx, top}}},
             {"motion", {{"type", "flap"}, {"hinge", {0, 0}}}}},
            {{"name", "bottom_and_beach"},
             {"polyline", {{-8 * dx, 0}, {s.toe, 0}, {s.toe + top / slope, top}}},
             {"solid_side", "right"}}}},
          {"fluid_regions", {{{"polygon", {{0, 0}, {s.toe, 0}, {length, s.depth}, {0, s.depth}}}}}},
          {"gauges", {{{"name", "gauge"}, {"kind", "elevation"}, {"x", 0.5}}}},
          {"waves", waves}};
}

// The same tank with a piston: a vertical wall at x = 0 that moves as a whole.
inline nlohmann::json piston_tank_json(const TankShape& s, const nlohmann::json& waves) {
  auto j = flap_tank_json(s, waves);
  j["walls"][0]["name"] = "piston";
  j["walls"][0]["motion"] = {{"type", "piston"}};
  return j;
}
