#pragma once
#include <nlohmann/json.hpp>

#include "wecopt/solver/case.hpp"

// A rectangular tank of still water, `length` x `depth`, walls 1.5x deeper.
inline nlohmann::json still_tank_json(double dx, double length, double depth, double end_time) {
  return {{"name", "still_tank_test"},
          {"dx", dx},
          {"end_time", end_time},
          {"write_snapshots", false},
          {"tank", {{"length", length}, {"height", 1.5 * depth}}},
          {"fluid_regions", {{{"rectangle", {{"min", {0, 0}}, {"max", {length, depth}}}}}}},
          {"gauges",
           {{{"name", "bottom"}, {"kind", "point"}, {"x", length / 2}, {"z", 0.0}},
            {{"name", "surface"}, {"kind", "elevation"}, {"x", length / 2}}}}};
}
