#pragma once
// A case: everything one simulation needs, read from JSON and validated.
// Geometry, fluid, numerics and gauges are the core; later modules add
// sections (waves, devices, bodies) through register_case_section.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/solver/body_spec.hpp"
#include "wecopt/solver/damping_zone.hpp"
#include "wecopt/solver/fluid_spec.hpp"
#include "wecopt/solver/gauge_spec.hpp"
#include "wecopt/solver/numerics.hpp"
#include "wecopt/solver/vec2.hpp"
#include "wecopt/solver/wall_spec.hpp"

namespace wecopt {

class Monitor;
class FieldReader;

// Optional: end the run once a time-averaged figure is resolved, at the
// first check (each whole period of the figure) after which its standard
// error relative to its value is at most `relative_se` and it rests on at
// least `min_periods` periods; else at end_time (docs/studies.md "stop_when").
struct StopRule {
  std::string figure;  // "EEI" (any monitor's) or "owc_chamber.EEI"
  double relative_se = 0.02;
  int min_periods = 10;
};

struct Case {
  std::string name;
  double dx = 0;
  double end_time = 0;
  double output_interval = 0;   // particle snapshots
  double sample_interval = 0;   // gauges and monitors
  bool write_snapshots = true;
  Vec2 gravity{0, -9.81};
  FluidProperties fluid;
  Numerics numerics;
  std::vector<WallSpec> walls;
  std::vector<FluidRegion> fluid_regions;
  std::vector<GaugeSpec> gauges;
  std::vector<BodySpec> bodies;
  std::optional<Vec2> domain_min, domain_max;  // particles leaving it are lost
  InitialPerturbation initial_perturbation;
  std::optional<StopRule> stop_when;

  // Set by a waves section: wave celerity c_w in (2.14), and the largest
  // group velocity for the c0 rule. Zero without waves.
  double wave_celerity = 0;
  double max_group_velocity = 0;
  double max_orbital_speed = 0;  // linear theory, at the crest: the waves' flow speed
  std::vector<DampingZone> damping_zones;
  // Monitors added by sections (devices, wave analysis): each run makes
  // its own, so one Case can be run many times.
  std::vector<std::function<std::shared_ptr<Monitor>(const Case&)>> monitors;

  // The case as read, every default filled in: the identity of the case.
  nlohmann::json canonical;

  double smoothing_length() const { return numerics.h_over_dx * dx; }
  double particle_mass() const { return fluid.rho0 * dx * dx; }
};

// A section of a case file owned by another module (e.g. "waves",
// "device"). Sections run after the core fields, by `stage` and then in
// registration order; a section may add walls, fluid regions, gauges and
// monitors. A section that builds geometry (a device) uses a stage below
// 0, so that sections that act on the walls (the waves section drives the
// paddle walls) see them whatever the order of registration.
using CaseSection = std::function<void(FieldReader&, Case&)>;
void register_case_section(const std::string& key, CaseSection section, int stage = 0);

// Reads and validates a case. Throws CaseError naming every bad field.
Case parse_case(const nlohmann::json& j);
// A case's "stop_when" on its own (`wecopt analyze --stop-when`), with the
// case's ranges; CaseError names the bad field.
StopRule parse_stop_rule(const nlohmann::json& j);
Case load_case_file(const std::string& path);

// Hash of the canonical JSON with numbers rounded to 10 significant
// digits, so 3.3 and 3.3000000001 are one case.
std::string canonical_hash(const nlohmann::json& canonical);
// The same rounding, applied to a JSON value (used for the hash and stored).
nlohmann::json round_numbers(const nlohmann::json& j, int significant_digits = 10);

// The c0 rule: an explicit override; else, by numerics.c0_rule,
//   group_velocity: 25 x the largest group velocity with waves (the thesis),
//                   10 sqrt(g H_max) without (H_max the tallest water column);
//   flow_speed:     10 max(U, sqrt(g H_max)), U = numerics.max_flow_speed or
//                   the waves' crest orbital speed. The hydrostatic term keeps
//                   rho g H_max / (rho0 c0^2), the still water's compression,
//                   at 1 %, as 10 U keeps the dynamic part (U / c0)^2 there.
double speed_of_sound(const Case& c);

}  // namespace wecopt
