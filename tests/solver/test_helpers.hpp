#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "wecopt/solver/case.hpp"
#include "wecopt/solver/run.hpp"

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

// A 1.0 m x 0.6 m dam break onto a 1:2 beach that starts 2 m from the
// column, dx = 0.02 (1,500 fluid particles), with the given numerics: the
// case of ContinuityAtWalls and WallGuard. The beach rises to 1.8 m, above
// the run-up (1.47 m measured), so no water leaves over its top.
inline nlohmann::json dam_break_onto_beach(const nlohmann::json& numerics, double end_time) {
  return {{"name", "dam_break_onto_beach"},
          {"dx", 0.02},
          {"end_time", end_time},
          {"sample_interval", 0.01},
          {"write_snapshots", false},
          {"walls", {{{"name", "tank"}, {"polyline", {{0, 1.8}, {0, 0}, {2.0, 0}, {5.6, 1.8}}}, {"solid_side", "right"}}}},
          {"fluid_regions", {{{"rectangle", {{"min", {0, 0}}, {"max", {1.0, 0.6}}}}}}},
          {"numerics", numerics}};
}

// Runs the case to its end in a scratch folder of its own (removed after)
// and returns the summary; the run must succeed.
inline nlohmann::json run_in_scratch_folder(const nlohmann::json& j, const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("wecopt_test_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  wecopt::RunOptions o;
  o.out_dir = dir.string();
  const auto summary = wecopt::run_case(wecopt::parse_case(j), o);
  EXPECT_EQ(summary["status"], "succeeded");
  fs::remove_all(dir);
  return summary;
}
