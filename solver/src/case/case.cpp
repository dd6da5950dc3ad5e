#include "wecopt/solver/case.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

#include "wecopt/solver/damping_zone.hpp"
#include "wecopt/solver/error.hpp"
#include "wecopt/solver/field_reader.hpp"
#include "wecopt/solver/geometry.hpp"
#include "wecopt/solver/scheme_preset.hpp"
#include "wecopt/solver/sha256.hpp"

namespace wecopt {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double max_particles = 5e6;

struct RegisteredSection {
  std::string key;
  CaseSection read;
  int stage = 0;
};
std::vector<RegisteredSection>& sections() {
  static std::vector<RegisteredSection> s;
  return s;
}
std::mutex& sections_mutex() {
  static std::mutex m;
  return m;
}


void read_numerics(FieldReader& r, Numerics& n) {
  // The scheme first: its preset sets the defaults every other field falls back to.
  n.scheme = r.string("scheme", n.scheme, scheme_names());
  apply_scheme_preset(n.scheme, n);
  n.h_over_dx = r.number("h_over_dx", n.h_over_dx, 1.0, 2.0);
  n.cfl = r.number("cfl", n.cfl, 0.01, 1.0);
  r.retired("time_integration", "predictor_corrector",
            "Stormer-Verlet was removed in issue 32 (docs/solver.md, \"Switches removed\")");
  n.force_cfl = r.number("force_cfl", n.force_cfl, 0.01, 1.0);
  n.c0 = r.optional_number("c0", 1e-3, 1e5);
  n.c0_rule = r.string("c0_rule", n.c0_rule, {"group_velocity", "flow_speed"});
  n.max_flow_speed = r.optional_number("max_flow_speed", 1e-4, 1e4);
  n.density_guard = r.string("density_guard", n.density_guard, {"warn", "stop", "off"});
  n.density_guard_limit = r.number("density_guard_limit", n.density_guard_limit, 1e-4, 0.5);
  n.density_filter_interval =
      static_cast<int>(r.integer("density_filter_interval", n.density_filter_interval, 0, 100000));
  n.vfs_epsilon = r.number("vfs_epsilon", n.vfs_epsilon, 0.0, 1.0);
  n.apd_beta = r.number("apd_beta", n.apd_beta, 0.0, 1.0);
  r.retired("apd_near_surface", "thesis",
            "the tangential APD near the surface was removed in issue 32: it let water into the walls "
            "(docs/solver.md, \"Switches removed\")");
  n.apd_max_shift = r.number("apd_max_shift", n.apd_max_shift, 0.0, 1.0);
  n.apd_density = r.string("apd_density", n.apd_density, {"carried", "follows_shift"});
  if (r.has("continuity_gradient") && r.raw("continuity_gradient")->is_string() &&
      r.raw("continuity_gradient")->get<std::string>() == "plain_at_solids")
    r.fail("continuity_gradient",
           "is \"plain_at_solids\": removed in issue 32, it cost the lambda/50 wave a seventh of its height and "
           "the wall guard keeps the walls tight without it; allowed: \"corrected\", \"plain\"");
  else
    n.continuity_gradient = r.string("continuity_gradient", n.continuity_gradient, {"corrected", "plain"});
  n.wall_guard = r.string("wall_guard", n.wall_guard, {"off", "reflect"});
  n.free_surface_ratio = r.number("free_surface_ratio", n.free_surface_ratio, 0.1, 0.95);
  n.csph_min_det = r.number("csph_min_det", n.csph_min_det, 0.0, 1.0);
  n.csph_min_neighbours = static_cast<int>(r.integer("csph_min_neighbours", n.csph_min_neighbours, 0, 200));
  n.viscosity_K = r.number("viscosity_K", n.viscosity_K, 0.0, 100.0);
  n.density_limit = r.number("density_limit", n.density_limit, 0.001, 1.0);
  n.lost_particle_limit = r.number("lost_particle_limit", n.lost_particle_limit, 0.0, 0.5);
  n.neighbour_skin = r.number("neighbour_skin", n.neighbour_skin, 0.0, 1.0);
  n.delta_sph = r.number("delta_sph", n.delta_sph, 0.0, 1.0);
  n.density_relaxation_time = r.number("density_relaxation_time", n.density_relaxation_time, 0.0, 1e4);
  n.artificial_viscosity = r.number("artificial_viscosity", n.artificial_viscosity, 0.0, 1.0);
  r.retired("vfs_symmetric", false,
            "the symmetric VFS was removed in issue 32 (docs/solver.md, \"Switches removed\")");
  n.pair_precision = r.string("pair_precision", n.pair_precision, {"double", "float"});
  if (n.scheme == "delta_plus") {
    n.shifting_R = r.number("shifting_R", n.shifting_R, 0.0, 1.0);
    n.shifting_n = r.number("shifting_n", n.shifting_n, 1.0, 8.0);
    if (n.pair_precision != "double")
      r.fail("pair_precision", "must be \"double\" under scheme \"delta_plus\" (its passes have no float form)");
  }
}

void read_wall(FieldReader& r, std::size_t i, Case& c) {
  WallSpec w;
  w.name = r.string("name", "wall" + std::to_string(i));
  const int shapes = r.has("polyline") + r.has("polygon") + r.has("rectangle");
  if (shapes != 1) {
    r.fail("", "needs exactly one of \"polyline\", \"polygon\" or \"rectangle\"");
    r.raw("polyline"), r.raw("polygon"), r.raw("rectangle"), r.raw("solid_side");
  } else if (r.has("polyline")) {
    w.points = r.points("polyline", 2);
    w.solid_on_right = r.string("solid_side", "right", {"right", "left"}) == "right";
  } else if (r.has("polygon")) {
    w.points = r.points("polygon", 3);
    w.closed = true;
    if (w.points.size() >= 3 && !polygon_is_simple(w.points)) r.fail("polygon", "must not cross itself");
  } else {
    w.points = r.rectangle("rectangle");
    w.closed = true;
  }
  for (std::size_t k = 1; k < w.points.size(); ++k)
    if (norm(w.points[k] - w.points[k - 1]) == 0) {
      r.fail(w.closed ? "polygon" : "polyline", "has a repeated point at index " + std::to_string(k));
      break;
    }
  w.layers = static_cast<int>(r.integer("layers", 4, 1, 10));
  if (r.has("motion")) r.object("motion", true, [&](FieldReader& m) { w.motion = make_motion(m, c); });
  c.walls.push_back(std::move(w));
}

void read_fluid_region(FieldReader& r, Case& c) {
  FluidRegion f;
  if (r.has("rectangle") == r.has("polygon")) {
    r.fail("", "needs exactly one of \"rectangle\" or \"polygon\"");
    r.raw("rectangle"), r.raw("polygon");
  } else if (r.has("polygon")) {
    f.polygon = r.points("polygon", 3);
    if (f.polygon.size() >= 3 && !polygon_is_simple(f.polygon)) r.fail("polygon", "must not cross itself");
  } else {
    f.polygon = r.rectangle("rectangle");
  }
  c.fluid_regions.push_back(std::move(f));
}

void read_gauge(FieldReader& r, std::size_t i, Case& c) {
  GaugeSpec g;
  g.name = r.string("name", "gauge" + std::to_string(i));
  g.kind = r.string("kind", "elevation", {"elevation", "point"}) == "point" ? GaugeKind::point : GaugeKind::elevation;
  g.x = r.number("x", std::nullopt, -inf, inf);
  if (g.kind == GaugeKind::point) g.z = r.number("z", std::nullopt, -inf, inf);
  for (const auto& other : c.gauges)
    if (other.name == g.name) r.fail("name", "\"" + g.name + "\" is used by another gauge");
  c.gauges.push_back(g);
}

// Checks that need the whole case: sizes, the domain, gauges inside it.
void check_consistency(FieldReader& r, Case& c, std::size_t sponges) {
  Vec2 lo{inf, inf}, hi{-inf, -inf};
  auto grow = [&](Vec2 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.z, p.z)};
  };
  double fluid_area = 0;
  for (const auto& f : c.fluid_regions) {
    for (auto p : f.polygon) grow(p);
    fluid_area += std::abs(polygon_area(f.polygon));
  }
  for (const auto& w : c.walls)
    for (auto p : w.points) grow(p);
  if (!(lo.x < hi.x) || c.dx <= 0) return;
  if (fluid_area / (c.dx * c.dx) > max_particles)
    r.fail("dx", "gives about " + std::to_string(static_cast<long>(fluid_area / (c.dx * c.dx))) +
                     " fluid particles; at most 5,000,000 are allowed: use a larger dx");
  if (fluid_area > 0 && fluid_area / (c.dx * c.dx) < 4)
    r.fail("dx", "is too coarse for the fluid regions (fewer than 4 particles)");
  const double margin = 8 * c.dx;
  if (!c.domain_min) c.domain_min = lo - Vec2{margin, margin};
  if (!c.domain_max) c.domain_max = hi + Vec2{margin, margin + 0.5 * (hi.z - lo.z)};
  if (c.domain_max->x <= c.domain_min->x || c.domain_max->z <= c.domain_min->z)
    r.fail("domain", "max must be above and to the right of min");
  for (std::size_t i = 0; i < c.gauges.size(); ++i) {
    const auto& g = c.gauges[i];
    const std::string field = "gauges/" + std::to_string(i) + "/x";
    if (g.x < lo.x || g.x > hi.x)
      r.fail(field, "is " + std::to_string(g.x) + ", outside the tank [" + std::to_string(lo.x) + ", " +
                        std::to_string(hi.x) + "]");
    if (g.kind == GaugeKind::point && (g.z < lo.z || g.z > hi.z))
      r.fail("gauges/" + std::to_string(i) + "/z", "is outside the tank [" + std::to_string(lo.z) + ", " +
                                                       std::to_string(hi.z) + "]");
  }
  if (c.output_interval > c.end_time) r.fail("output_interval", "must not exceed end_time");
  for (std::size_t i = 0; i < sponges; ++i) {
    const auto& z = c.damping_zones[i];
    if (std::max(z.x0, z.x1) <= lo.x || std::min(z.x0, z.x1) >= hi.x)
      r.fail("damping_zones/" + std::to_string(i) + "/x0",
             "the zone [" + std::to_string(std::min(z.x0, z.x1)) + ", " + std::to_string(std::max(z.x0, z.x1)) +
                 "] m lies outside the tank [" + std::to_string(lo.x) + ", " + std::to_string(hi.x) + "] m");
  }
}

}  // namespace

void register_case_section(const std::string& key, CaseSection section, int stage) {
  std::lock_guard lock(sections_mutex());
  auto& all = sections();
  for (auto& s : all)
    if (s.key == key) {
      s.read = std::move(section);
      s.stage = stage;
      return;
    }
  // Kept sorted by stage; equal stages stay in registration order.
  auto at = std::upper_bound(all.begin(), all.end(), stage,
                             [](int st, const RegisteredSection& s) { return st < s.stage; });
  all.insert(at, RegisteredSection{key, std::move(section), stage});
}

namespace {
StopRule read_stop_rule(FieldReader& f) {
  StopRule rule;
  rule.figure = f.string("figure", std::nullopt);
  if (rule.figure.empty()) f.fail("figure", "must name a figure of merit, e.g. \"EEI\"");
  rule.relative_se = f.number("relative_se", std::nullopt, 1e-6, 1.0);
  rule.min_periods = static_cast<int>(f.integer("min_periods", 10, 3, 100000));
  return rule;
}
}  // namespace

StopRule parse_stop_rule(const nlohmann::json& j) {
  std::vector<FieldError> errors;
  FieldReader r(j, "", errors, nullptr);
  StopRule rule;
  if (j.is_object()) rule = read_stop_rule(r);
  else errors.push_back({"", "must be an object {\"figure\", \"relative_se\", \"min_periods\"}"});
  if (!errors.empty()) throw CaseError(errors);
  return rule;
}

Case parse_case(const nlohmann::json& j) {
  std::vector<FieldError> errors;
  Case c;
  c.canonical = nlohmann::json::object();
  FieldReader r(j, "", errors, &c.canonical);
  if (!j.is_object()) throw CaseError(errors);

  c.name = r.string("name", "case");
  c.dx = r.number("dx", std::nullopt, 1e-4, 10.0);
  c.end_time = r.number("end_time", std::nullopt, 1e-6, 1e5);
  c.output_interval = r.number("output_interval", c.end_time / 50, 1e-6, 1e5);
  c.sample_interval = r.number("sample_interval", std::min(0.01, c.output_interval), 1e-6, 1e5);
  c.write_snapshots = r.boolean("write_snapshots", true);
  c.gravity = {0, -r.number("gravity", 9.81, 0.0, 100.0)};
  r.object("fluid", false, [&](FieldReader& f) {
    c.fluid.rho0 = f.number("rho0", 1000.0, 1.0, 1e5);
    c.fluid.nu = f.number("nu", 1e-6, 0.0, 1.0);
    c.fluid.gamma = f.number("gamma", 7.0, 1.0, 10.0);
  });
  r.object("numerics", false, [&](FieldReader& n) { read_numerics(n, c.numerics); });
  // A section (e.g. "device") may build the geometry itself: walls and
  // fluid regions are then optional here, and checked once it has run.
  std::vector<RegisteredSection> extra;
  {
    std::lock_guard lock(sections_mutex());
    extra = sections();
  }
  bool section_geometry = false;
  for (const auto& s : extra) section_geometry = section_geometry || r.has(s.key);
  r.array("fluid_regions", !section_geometry, [&](FieldReader& f, std::size_t) { read_fluid_region(f, c); });
  if (r.has("tank")) {
    r.object("tank", true, [&](FieldReader& t) {
      const double length = t.number("length", std::nullopt, 1e-3, 1e5);
      const double height = t.number("height", std::nullopt, 1e-3, 1e5);
      WallSpec w;
      w.name = "tank";
      w.points = {{0, height}, {0, 0}, {length, 0}, {length, height}};
      w.layers = static_cast<int>(t.integer("layers", 4, 1, 10));
      c.walls.push_back(w);
    });
  }
  r.array("walls", !r.has("tank") && !section_geometry, [&](FieldReader& w, std::size_t i) { read_wall(w, i, c); });
  // Read only where given, so that the canonical form (the case's hash) of
  // every case without it stays what it was.
  if (r.has("initial_perturbation"))
    r.object("initial_perturbation", true, [&](FieldReader& f) {
      c.initial_perturbation.amplitude = f.number("amplitude", std::nullopt, 0.0, 0.01);
      c.initial_perturbation.seed = static_cast<std::uint64_t>(f.integer("seed", std::nullopt, 0, 2147483647));
    });
  if (r.has("stop_when")) r.object("stop_when", true, [&](FieldReader& f) { c.stop_when = read_stop_rule(f); });
  r.array("gauges", false, [&](FieldReader& g, std::size_t i) { read_gauge(g, i, c); });
  r.array("bodies", false, [&](FieldReader& b, std::size_t i) { read_body(b, i, c); });
  // Read before the sections, so a waves section's own zones come after these.
  // Sponge layers of their own, without a paddle (a roll-decay tank's two ends).
  r.array("damping_zones", false,
          [&](FieldReader& z, std::size_t) { c.damping_zones.push_back(read_damping_zone(z, c.dx)); });
  const std::size_t sponges = c.damping_zones.size();
  if (r.has("domain"))
    r.object("domain", true, [&](FieldReader& d) {
      c.domain_min = d.point("min");
      c.domain_max = d.point("max");
    });
  for (auto& s : extra)
    if (r.has(s.key)) r.object(s.key, true, [&](FieldReader& f) { s.read(f, c); });
  r.finish();
  // After a section's own errors a paddle it did not drive is no news.
  const bool read_cleanly = errors.empty();
  for (const auto& w : c.walls)
    if (read_cleanly && w.motion)
      if (auto why = w.motion->unready()) errors.push_back(*why);
  if (errors.empty() && c.fluid_regions.empty())
    r.fail("fluid_regions", "is empty: a case needs at least one fluid region (or a section that makes them)");
  if (errors.empty()) check_consistency(r, c, sponges);
  if (errors.empty()) check_bodies(r, c);
  if (!errors.empty()) throw CaseError(errors);
  return c;
}

Case load_case_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CaseError(std::vector<FieldError>{{"", "cannot open case file " + path}});
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::parse_error& e) {
    throw CaseError(std::vector<FieldError>{{"", path + " is not valid JSON: " + e.what()}});
  }
  return parse_case(j);
}

nlohmann::json round_numbers(const nlohmann::json& j, int digits) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (v == 0 || !std::isfinite(v)) return v;
    std::ostringstream os;
    os.precision(digits);
    os << v;
    return std::stod(os.str());
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : j) out.push_back(round_numbers(e, digits));
    return out;
  }
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : j.items()) out[k] = round_numbers(v, digits);
    return out;
  }
  return j;
}

std::string canonical_hash(const nlohmann::json& canonical) {
  // nlohmann::json objects are std::map-backed: dump() sorts keys.
  return sha256_hex(round_numbers(canonical).dump());
}

double speed_of_sound(const Case& c) {
  if (c.numerics.c0) return *c.numerics.c0;
  double column = 0;
  for (const auto& f : c.fluid_regions) {
    double lo = inf, hi = -inf;
    for (auto p : f.polygon) lo = std::min(lo, p.z), hi = std::max(hi, p.z);
    column = std::max(column, hi - lo);
  }
  const double hydrostatic = std::sqrt(std::abs(c.gravity.z) * column);
  if (c.numerics.c0_rule == "flow_speed")
    return 10 * std::max(c.numerics.max_flow_speed.value_or(c.max_orbital_speed), hydrostatic);
  if (c.max_group_velocity > 0) return 25 * c.max_group_velocity;
  return 10 * hydrostatic;
}

}  // namespace wecopt
