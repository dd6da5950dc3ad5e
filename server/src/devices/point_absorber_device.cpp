// The section 6.2.2 point absorber as a device of the study engine: a box
// heaving in the 6.2.1 flume against a linear PTO damper, b_PTO the knob.
// The case is the one scripts/make_body_cases.py writes for the thesis'
// b_PTO = 0, 240 and 1100 N s/m: a flap hinged on the bed at x = 0, a flat
// bed to the beach toe, a 1/2 beach with a damping zone over it, the buoy
// floating at its equilibrium draft (density x height) with its centre at
// buoy_x. docs/bodies.md describes the body model.
#include <cmath>
#include <cstdio>

#include "../builtin_devices.hpp"
#include "sea_state_wave.hpp"
#include "wecopt/solver/field_reader.hpp"

namespace wecopt::server {
namespace {

constexpr double rho_water = 1000.0;  // the solver's default rho0 (case.hpp)

std::string num(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.6g", v);
  return s;
}

struct PointAbsorberTank {
  double depth = 1.1, flat_length = 4.75, beach_slope = 0.5, wall_height = 1.6;
  double width = 0.5, height = 0.22, density = 500, buoy_x = 3.4;
  double b_pto = 0, spring = 0;
  double end_time = 20, analysis_start = 8;
  double draft() const { return height * density / rho_water; }
  double shore_x() const { return flat_length + depth / beach_slope; }
};

PointAbsorberTank read_tank(const nlohmann::json& fixed, const nlohmann::json& variables,
                            std::vector<FieldError>& errors) {
  PointAbsorberTank t;
  FieldReader r(fixed, "/fixed", errors);
  // A knob the study does not vary is a fixed parameter with the thesis' value.
  auto knob = [&](const char* name, double fallback, double lo, double hi) {
    if (variables.contains(name)) return variables[name].get<double>();
    return r.number(name, fallback, lo, hi);
  };
  t.depth = r.number("depth", t.depth, 0.05, 100);
  t.flat_length = r.number("flat_length", t.flat_length, 0.5, 1000);
  t.beach_slope = r.number("beach_slope", t.beach_slope, 0.05, 5);
  t.wall_height = r.number("wall_height", t.wall_height, 0.05, 200);
  t.width = knob("width", t.width, 0.01, 100);
  t.height = knob("height", t.height, 0.01, 100);
  t.density = knob("density", t.density, 1, 999);
  t.buoy_x = knob("buoy_x", t.buoy_x, 0.01, 1000);
  t.b_pto = knob("b_PTO", 0.0, 0, 1e6);
  t.spring = knob("spring", 0.0, 0, 1e8);
  t.end_time = r.number("end_time", t.end_time, 0.1, 1e4);
  t.analysis_start = r.number("analysis_start", t.analysis_start, 0, 1e4);
  if (fixed.contains("min_particles_per_height")) r.number("min_particles_per_height", std::nullopt, 1, 1000);
  r.finish();
  return t;
}

void check_tank(const PointAbsorberTank& t, double dx, double wave_height, std::vector<FieldError>& e) {
  auto fail = [&](const std::string& field, const std::string& message) { e.push_back({field, message}); };
  const double keel = t.depth - t.draft(), top = keel + t.height;
  if (keel < 4 * dx)
    fail("/fixed/depth", "is " + num(t.depth) + " m; the buoy's keel at its draft " + num(t.draft()) +
                             " m would be " + num(keel) + " m above the bed, less than 4 dx = " + num(4 * dx) +
                             " m: deepen the water or lighten the buoy");
  if (t.width < 4 * dx || t.height < 4 * dx)
    fail("/resolution/dx", "gives dx = " + num(dx) + " m, too coarse for a buoy " + num(t.width) + " m x " +
                               num(t.height) + " m: each side needs at least 4 particles (dx <= " +
                               num(std::min(t.width, t.height) / 4) + " m)");
  if (t.buoy_x - t.width / 2 < t.depth || t.buoy_x + t.width / 2 > t.flat_length)
    fail("/fixed/buoy_x", "is " + num(t.buoy_x) + " m; the buoy must lie over the flat bed, at least one depth (" +
                              num(t.depth) + " m) from the flap: buoy_x in [" + num(t.depth + t.width / 2) + ", " +
                              num(t.flat_length - t.width / 2) + "] m");
  if (t.wall_height < std::max(top, t.depth + wave_height) + 4 * dx)
    fail("/fixed/wall_height", "is " + num(t.wall_height) + " m; the flap and beach must rise above the buoy's top (" +
                                   num(top) + " m) and the wave crests (" + num(t.depth + wave_height) +
                                   " m) by 4 dx: at least " + num(std::max(top, t.depth + wave_height) + 4 * dx) + " m");
  if (t.analysis_start >= t.end_time)
    fail("/fixed/analysis_start", "is " + num(t.analysis_start) + " s; must be before end_time = " +
                                      num(t.end_time) + " s");
}

nlohmann::json point(double x, double z) { return nlohmann::json::array({x, z}); }

nlohmann::json build_point_absorber_case(const nlohmann::json& fixed, const nlohmann::json& variables,
                                         const nlohmann::json& sea_state, double dx_fraction) {
  std::vector<FieldError> errors;
  const PointAbsorberTank t = read_tank(fixed, variables, errors);
  if (!errors.empty()) throw CaseError(std::move(errors));
  const nlohmann::json wave = regular_wave(sea_state, "point_absorber");
  const double H = wave["H"].get<double>(), T = wave["T"].get<double>();
  const double dx = dx_fraction * t.depth;
  check_tank(t, dx, H, errors);
  if (!errors.empty()) throw CaseError(std::move(errors));

  const double keel = t.depth - t.draft(), top = t.wall_height;
  const double beach_top_x = t.flat_length + top / t.beach_slope;
  nlohmann::json flap = {{"name", "flap"},
                         {"polygon", {point(-4 * dx, 0), point(0, 0), point(0, top), point(-4 * dx, top)}},
                         {"motion", {{"type", "flap"}, {"hinge", point(0, 0)}}}};
  nlohmann::json bed = {{"name", "bottom_and_beach"},
                        {"polyline", {point(-8 * dx, 0), point(t.flat_length, 0), point(beach_top_x, top)}},
                        {"solid_side", "right"}};
  nlohmann::json water = {{"polygon", {point(0, 0), point(t.flat_length, 0), point(t.shore_x(), t.depth),
                                       point(0, t.depth)}}};
  nlohmann::json buoy = {
      {"name", "buoy"},
      {"rectangle", {{"min", point(t.buoy_x - t.width / 2, keel)}, {"max", point(t.buoy_x + t.width / 2, keel + t.height)}}},
      {"density", t.density},
      {"dof", "heave"},
      {"pto", {{"damping", t.b_pto}}},
      {"analysis", {{"from_time", t.analysis_start}, {"wave_height", H}, {"wave_period", T}, {"water_depth", t.depth}}}};
  if (t.spring > 0) buoy["pto"]["stiffness"] = t.spring;
  nlohmann::json waves = {{"regular", {{"height", H}, {"period", T}}},
                          {"damping_zones", {{{"x0", t.flat_length}, {"x1", t.shore_x()}, {"beta", 10}}}}};
  if (fixed.contains("min_particles_per_height")) waves["min_particles_per_height"] = fixed["min_particles_per_height"];

  const std::string name = design_name("point_absorber", variables) + " H=" + num(H) + " T=" + num(T) + " dx=" + num(dx);
  return {{"name", name},
          {"dx", dx},
          {"end_time", t.end_time},
          {"output_interval", t.end_time / 20},
          {"sample_interval", std::min(0.01, T / 100)},
          {"write_snapshots", false},
          {"walls", {flap, bed}},
          {"fluid_regions", {water}},
          {"bodies", {buoy}},
          {"gauges", {{{"name", "incident"}, {"kind", "elevation"}, {"x", t.buoy_x / 2}}}},
          {"waves", waves}};
}

}  // namespace

DeviceBuilder point_absorber_device() {
  DeviceBuilder d;
  d.kind = "point_absorber";
  d.summary = "heaving box with a linear PTO, section 6.2.2 (fixed: depth, width, height, density, buoy_x, "
              "end_time s (20), analysis_start s (8))";
  d.variables = {{"b_PTO", 0.0, 1e6, "N s/m"}, {"spring", 0.0, 1e8, "N/m"}, {"width", 0.01, 100, "m"},
                 {"height", 0.01, 100, "m"},   {"density", 1, 999, "kg/m^3"}, {"buoy_x", 0.01, 1000, "m"}};
  d.figures = {{"mean_power", "W/m"}, {"efficiency", "1"}, {"capture_width", "m"}, {"heave_amplitude", "m"}};
  d.build_case = build_point_absorber_case;
  d.read_figures = figures_from_results({{"mean_power", "buoy.mean_power"},
                                         {"efficiency", "buoy.efficiency"},
                                         {"capture_width", "buoy.capture_width"},
                                         {"heave_amplitude", "buoy.heave_amplitude"}});
  return d;
}

}  // namespace wecopt::server
