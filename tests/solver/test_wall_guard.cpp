// numerics.wall_guard "reflect": a fluid particle found more than dx/2 past
// a fixed wall's line is mirrored back through its nearest point on the
// line and loses its velocity into the wall; nothing else is touched.
//
// The unit cases place particles by hand around the still tank's bed and
// corner and a polygon obstacle, with positions and velocities whose
// mirror images are exact. The flow case is the dam break onto a 1:2 beach
// of test_continuity_at_walls.cpp, under the printed continuity (2.9):
// there the first particle is inside the beach by 0.5 s and the run fails
// at 1.6 s with 11 lost (that file checks the leak itself, within 1.2 s).
// With the guard no particle may be inside a wall at any sample, none
// lost, over 2 s, and the guard must have acted (or the case no longer
// tests it).
#include <gtest/gtest.h>

#include "test_helpers.hpp"
#include "wecopt/solver/wall_guard.hpp"

using namespace wecopt;

namespace {
constexpr double dx = 0.02;

Case guarded_tank(const std::string& guard) {
  auto j = still_tank_json(dx, 1.0, 0.5, 0.1);
  j["walls"] = {{{"name", "obstacle"}, {"rectangle", {{"min", {0.6, 0.1}}, {"max", {0.8, 0.2}}}}}};
  j["walls"].push_back({{"name", "tank"}, {"polyline", {{0, 0.75}, {0, 0}, {1.0, 0}, {1.0, 0.75}}}});
  j.erase("tank");
  j["fluid_regions"] = {{{"rectangle", {{"min", {0, 0}}, {"max", {0.5, 0.5}}}}}};
  j["numerics"] = {{"wall_guard", guard}};
  return parse_case(j);
}

ParticleSet fluid_at(const std::vector<std::array<double, 4>>& xzuw) {
  ParticleSet p;
  for (const auto& q : xzuw) {
    p.add(ParticleKind::fluid, -1, {q[0], q[1]}, 1000.0);
    p.u.back() = q[2], p.w.back() = q[3];
  }
  return p;
}
}  // namespace

TEST(WallGuard, MirrorsAParticlePastTheBedAndTakesAwayItsVelocityIntoIt) {
  const WallGuard guard(guarded_tank("reflect"));
  ASSERT_TRUE(guard.active());
  auto p = fluid_at({{0.3, -0.014, 0.3, -0.5},   // 0.7 dx into the bed, sinking
                     {0.4, -0.012, 0.1, 0.2},    // 0.6 dx in, already rising
                     {0.2, -0.006, 0.0, -1.0},   // 0.3 dx in: left to the wall's pressure
                     {0.15, 0.01, 0.0, -1.0},    // above the line: untouched
                     {0.1, -0.05, 0.0, -1.0}});  // 2.5 dx deep, past half the wall: untouched
  EXPECT_EQ(guard.apply(p), 2u);
  EXPECT_DOUBLE_EQ(p.x[0], 0.3);
  EXPECT_NEAR(p.z[0], 0.014, 1e-15);
  EXPECT_DOUBLE_EQ(p.u[0], 0.3);  // along the wall: kept
  EXPECT_DOUBLE_EQ(p.w[0], 0.0);
  EXPECT_NEAR(p.z[1], 0.012, 1e-15);
  EXPECT_DOUBLE_EQ(p.w[1], 0.2);  // out of the wall: kept
  EXPECT_DOUBLE_EQ(p.z[2], -0.006);
  EXPECT_DOUBLE_EQ(p.w[2], -1.0);
  EXPECT_DOUBLE_EQ(p.z[3], 0.01);
  EXPECT_DOUBLE_EQ(p.z[4], -0.05);
}

TEST(WallGuard, PutsAParticleInTheTanksCornerBackThroughTheCorner) {
  const WallGuard guard(guarded_tank("reflect"));
  auto p = fluid_at({{-0.009, -0.012, -0.6, -0.8}});  // 0.75 dx from the corner
  EXPECT_EQ(guard.apply(p), 1u);
  EXPECT_NEAR(p.x[0], 0.009, 1e-15);
  EXPECT_NEAR(p.z[0], 0.012, 1e-15);
  // The inward direction is the corner's diagonal (0.6, 0.8) the other way.
  EXPECT_NEAR(p.u[0], 0.0, 1e-15);
  EXPECT_NEAR(p.w[0], 0.0, 1e-15);
}

TEST(WallGuard, MirrorsAParticleOutOfAPolygonWallThroughItsNearestSide) {
  const WallGuard guard(guarded_tank("reflect"));
  auto p = fluid_at({{0.7, 0.185, 0.0, -0.4},    // 0.015 under the obstacle's top
                     {0.615, 0.15, 0.2, 0.0}});  // 0.015 inside its left side
  EXPECT_EQ(guard.apply(p), 2u);
  EXPECT_NEAR(p.z[0], 0.215, 1e-15);
  EXPECT_DOUBLE_EQ(p.w[0], 0.0);
  EXPECT_NEAR(p.x[1], 0.585, 1e-15);
  EXPECT_DOUBLE_EQ(p.u[1], 0.0);
}

TEST(WallGuard, OffMovesNothing) {
  const WallGuard guard(guarded_tank("off"));
  EXPECT_FALSE(guard.active());
  auto p = fluid_at({{0.3, -0.014, 0.3, -0.5}});
  EXPECT_EQ(guard.apply(p), 0u);
  EXPECT_DOUBLE_EQ(p.z[0], -0.014);
  EXPECT_DOUBLE_EQ(p.w[0], -0.5);
}

TEST(WallGuard, AnUnknownGuardIsRefusedWithTheAllowedValues) {
  auto j = still_tank_json(dx, 1.0, 0.5, 0.1);
  j["numerics"] = {{"wall_guard", "bounce"}};
  try {
    parse_case(j);
    FAIL() << "accepted wall_guard \"bounce\"";
  } catch (const CaseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("numerics/wall_guard"), std::string::npos) << what;
    EXPECT_NE(what.find("reflect"), std::string::npos) << what;
  }
}

TEST(WallGuard, KeepsTheDamBreakOutOfTheBeachUnderThePrintedContinuity) {
  const auto summary = run_in_scratch_folder(
      dam_break_onto_beach({{"continuity_gradient", "corrected"}, {"wall_guard", "reflect"}}, 2.0), "wall_guard");
  const auto& walls = summary["figures"]["wall_penetration"];
  std::printf("guarded, 2 s: peak %g inside, %g reflections, %g lost\n", walls["peak_fluid_in_solids"].get<double>(),
              walls["wall_reflections"].get<double>(), summary["particles"]["lost"].get<double>());
  EXPECT_EQ(walls["peak_fluid_in_solids"], 0);
  EXPECT_EQ(summary["particles"]["lost"], 0);
  EXPECT_GT(walls["wall_reflections"], 0);
}
