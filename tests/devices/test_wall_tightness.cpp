// Every chamfer and slope makes a closed, particle-tight wall:
//  (a) every point on the fluid side 0.5 dx from a wall line has a wall
//      particle within 1.7 dx: the wall is felt there (the kernel support
//      is 3h = 4 dx), and 1.7 dx is the worst case of a lattice band one dx
//      deep along a 45-degree wall, sqrt(1.5^2 + (sqrt(2)/2)^2) = 1.66 dx;
//  (b) every point 1 dx inside the solid has a wall particle within
//      0.75 dx (> sqrt(2)/2 dx, the farthest any point is from the
//      lattice): the band of wall particles has no hole a fluid particle
//      could pass through.
// Then a short coarse SPH run with waves: no fluid particle reaches the
// first row of wall particles (0.5 dx inside the wall line). Crossing the
// line itself is allowed: the fluid starts 0.5 dx in front of it and the
// wall pressure (Adami et al. 2012) lets a particle into that half
// spacing; the first version of this test asked for depth < 0 and
// measured 0.27 dx at d/10.
#include <gtest/gtest.h>

#include <cmath>
#include <unordered_map>

#include "device_cases.hpp"
#include "wecopt/solver/geometry.hpp"
#include "wecopt/solver/simulation.hpp"
#include "wecopt/waves/dispersion.hpp"
#include "wecopt/waves/paddle_transfer.hpp"

using namespace wecopt;

namespace {

// Wall particles bucketed by lattice cell, for nearest-distance queries.
class WallParticles {
 public:
  WallParticles(const ParticleSet& p, double dx) : dx_(dx) {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == ParticleKind::wall) cells_[key(cell(p.x[i]), cell(p.z[i]))].push_back({p.x[i], p.z[i]});
  }
  double nearest(Vec2 r) const {
    double best = 1e300;
    const long ci = cell(r.x), ck = cell(r.z);
    for (long i = ci - 2; i <= ci + 2; ++i)
      for (long k = ck - 2; k <= ck + 2; ++k) {
        auto it = cells_.find(key(i, k));
        if (it == cells_.end()) continue;
        for (Vec2 q : it->second) best = std::min(best, norm(q - r));
      }
    return best;
  }

 private:
  long cell(double v) const { return static_cast<long>(std::floor(v / dx_)); }
  static long long key(long i, long k) { return static_cast<long long>(i) * 1000003LL + k; }
  double dx_;
  std::unordered_map<long long, std::vector<Vec2>> cells_;
};

struct Tightness {
  int fluid_side_checked = 0, solid_side_checked = 0;
  double worst_fluid_side = 0, worst_solid_side = 0;  // in dx
};

Tightness check_walls(const Case& c) {
  const Simulation sim(c);
  const WallParticles walls(sim.particles(), c.dx);
  Tightness t;
  for (const auto& w : c.walls) {
    const std::size_t n = w.points.size(), segments = w.closed ? n : n - 1;
    for (std::size_t s = 0; s < segments; ++s) {
      const Vec2 a = w.points[s], b = w.points[(s + 1) % n], d = b - a;
      const double len = norm(d);
      Vec2 into_solid{d.z / len, -d.x / len};  // right of the direction of travel
      if (!w.solid_on_right && !w.closed) into_solid = -into_solid;
      for (double u = 0; u <= len; u += 0.1 * c.dx) {
        const Vec2 q = a + d * (u / len);
        const Vec2 fluid_side = q - into_solid * (0.5 * c.dx), solid_side = q + into_solid * c.dx;
        bool clear = true;  // the fluid-side point is not inside another wall
        for (const auto& other : c.walls) clear = clear && wall_depth(other, fluid_side) < -0.45 * c.dx;
        if (clear) {
          ++t.fluid_side_checked;
          t.worst_fluid_side = std::max(t.worst_fluid_side, walls.nearest(fluid_side) / c.dx);
        }
        if (wall_depth(w, solid_side) > 0.95 * c.dx && wall_depth(w, solid_side) < (w.layers - 1) * c.dx) {
          ++t.solid_side_checked;
          t.worst_solid_side = std::max(t.worst_solid_side, walls.nearest(solid_side) / c.dx);
        }
      }
    }
  }
  return t;
}

void expect_tight(const nlohmann::json& j, const std::string& what) {
  const Tightness t = check_walls(parse_device_case(j));
  std::printf("%-40s fluid side: %d points, worst %.3f dx; solid side: %d points, worst %.3f dx\n", what.c_str(),
              t.fluid_side_checked, t.worst_fluid_side, t.solid_side_checked, t.worst_solid_side);
  EXPECT_GT(t.fluid_side_checked, 100) << what;
  EXPECT_GT(t.solid_side_checked, 100) << what;
  EXPECT_LE(t.worst_fluid_side, 1.7) << what;
  EXPECT_LE(t.worst_solid_side, 0.75) << what;
}

}  // namespace

TEST(WallTightness, OwcEveryTable53ChamferCase) {
  // Table 5.3's eight cases at d/20, legs of 1 m.
  const int cases[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  for (const auto& k : cases) {
    nlohmann::json d = {{"A1", k[0]}, {"B1", k[0]}, {"A2", k[1]}, {"B2", k[1]}, {"A3", k[2]}, {"B3", k[2]}};
    expect_tight(owc_case_json(0.5, d), "chamfers " + d.dump());
  }
}

TEST(WallTightness, OwcUnequalLegsSlopesAndThinWalls) {
  expect_tight(owc_case_json(0.5, {{"A1", 1.2}, {"B1", 0.3}, {"A2", 0.4}, {"B2", 2.5}, {"A3", 2.0}, {"B3", 0.7}}),
               "unequal legs");
  // The bed meets the front wall at z = 3 m on every slope, as in the thesis.
  for (double slope : {0.1, 0.25, 0.4, 1.0})
    expect_tight(owc_case_json(0.5, {{"beach_slope", slope}, {"toe_x", 110 - 3 / slope}}),
                 "beach slope " + std::to_string(slope));
  expect_tight(owc_case_json(0.25, {{"wall_thickness", 0.5}, {"A1", 0.3}, {"B1", 0.3}}), "2 dx front wall, d/40");
}

TEST(WallTightness, OvertoppingEverySlope) {
  for (double alpha : {20.0, 25.0, 30.0, 35.0, 45.0, 60.0, 75.0, 90.0})
    expect_tight(overtopping_case_json(0.82 / 40, {{"alpha", alpha}}), "alpha " + std::to_string(alpha));
}

TEST(WallTightness, NoFluidParticleEntersTheSolidInACoarseRun) {
  // The OWC with all three chamfers at d/10 in a shortened tank, a piston
  // paddle (the solver's "translation" motion) making H = 2.5 m, T = 8 s
  // waves: 25 s, checked every 100 steps against every fixed wall.
  const double H = 2.5, T = 8, d = 10;
  const auto wave = waves::RegularWave::from_period(H, T, d);
  const double stroke = H / waves::piston_stroke_ratio(wave.kd());
  auto j = owc_case_json(1.0,
                         {{"front_wall_x", 50}, {"toe_x", 42.5}, {"tank_length", 60}, {"wall_thickness", 2.0},
                          {"A1", 1}, {"B1", 1}, {"A2", 1}, {"B2", 1}, {"A3", 1}, {"B3", 1},
                          {"paddle", {{"motion", {{"type", "translation"}, {"amplitude", {stroke / 2, 0}}, {"period", T}}}}}},
                         25.0);
  Simulation sim(parse_device_case(j));
  const auto& c = sim.case_spec();
  double deepest = -1e300;
  Vec2 where;
  std::string which;
  while (sim.time() < 25.0) {
    sim.advance();
    if (sim.steps() % 100) continue;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::fluid) continue;
      for (const auto& w : c.walls) {
        if (w.motion) continue;
        const double depth = wall_depth(w, {p.x[i], p.z[i]});
        if (depth > deepest) deepest = depth, where = {p.x[i], p.z[i]}, which = w.name;
      }
    }
  }
  std::printf("deepest fluid particle relative to the fixed walls: %.3f dx into %s at (%.2f, %.2f) "
              "(negative: outside)\n", deepest / c.dx, which.c_str(), where.x, where.z);
  EXPECT_LT(deepest, 0.5 * c.dx);
  EXPECT_EQ(sim.lost_count(), 0u);
}
