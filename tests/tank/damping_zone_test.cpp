// The damping zone (2.23)-(2.24): each step scales a fluid particle's
// velocity by f_r = 1 - dt beta ((x - x0)/(x1 - x0))^2 inside [x0, x1].
#include <gtest/gtest.h>

#include <cmath>

#include "wecopt/solver/damping_zone.hpp"
#include "wecopt/solver/simulation.hpp"

using namespace wecopt;

TEST(DampingZone, FactorIsQuadraticInTheZoneAndOneOutside) {
  const DampingZone z{1.0, 2.0, 10.0};
  EXPECT_DOUBLE_EQ(damping_factor(z, 0.9, 1e-3), 1.0);
  EXPECT_DOUBLE_EQ(damping_factor(z, 1.0, 1e-3), 1.0);
  EXPECT_DOUBLE_EQ(damping_factor(z, 1.5, 1e-3), 1 - 1e-3 * 10 * 0.25);
  EXPECT_DOUBLE_EQ(damping_factor(z, 2.0, 1e-3), 1 - 1e-2);
  EXPECT_DOUBLE_EQ(damping_factor(z, 2.1, 1e-3), 1.0);
  const DampingZone reversed{2.0, 1.0, 10.0};  // damping towards -x
  EXPECT_DOUBLE_EQ(damping_factor(reversed, 1.25, 1e-3), 1 - 1e-3 * 10 * 0.5625);
  EXPECT_DOUBLE_EQ(damping_factor(z, 2.0, 1.0), 0.0);  // clamped, never reversed
}

// A weightless tank of water moving uniformly to the right: away from the
// walls the fluid's own accelerations are nearly zero, so one step's change
// of velocity is the zone's factor. Tolerance 2e-3 of the velocity: what a
// uniform flow's residual SPH accelerations change in one step (measured
// without the zone in the same test, below 5e-4).
TEST(DampingZone, ReducesVelocityAsEquation224) {
  const double dx = 0.02;
  nlohmann::json j = {{"name", "damping"},
                      {"dx", dx},
                      {"end_time", 1.0},
                      {"gravity", 0.0},
                      {"write_snapshots", false},
                      {"numerics", {{"c0", 20.0}}},
                      {"tank", {{"length", 1.0}, {"height", 0.6}}},
                      {"fluid_regions", {{{"rectangle", {{"min", {0, 0}}, {"max", {1.0, 0.4}}}}}}}};
  for (bool with_zone : {false, true}) {
    // A sponge of its own (no paddle), strong so that one step shows it.
    if (with_zone) j["damping_zones"] = {{{"x0", 0.3}, {"x1", 0.7}, {"beta", 200.0}}};
    const Case c = parse_case(j);
    ASSERT_EQ(c.damping_zones.size(), with_zone ? 1u : 0u);
    Simulation sim(c);
    auto& p = sim.mutable_particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == ParticleKind::fluid) p.u[i] = 0.1;
    sim.advance();
    const double dt = sim.dt();
    int checked = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::fluid || p.z[i] < 0.1 || p.z[i] > 0.3) continue;
      const double expected = with_zone ? 0.1 * damping_factor(c.damping_zones[0], p.x[i], dt) : 0.1;
      if (p.x[i] < 0.2 || p.x[i] > 0.8) continue;
      EXPECT_NEAR(p.u[i], expected, with_zone ? 2e-4 : 5e-5) << "x = " << p.x[i];
      ++checked;
    }
    EXPECT_GT(checked, 100);
    if (with_zone) EXPECT_LT(damping_factor(c.damping_zones[0], 0.7, dt), 0.95);  // the zone is felt
  }
}

TEST(DampingZone, ASpongeOfItsOwnMustLieInTheTankAndSpanADx) {
  nlohmann::json j = {{"name", "sponges"},
                      {"dx", 0.02},
                      {"end_time", 1.0},
                      {"tank", {{"length", 1.0}, {"height", 0.6}}},
                      {"fluid_regions", {{{"rectangle", {{"min", {0, 0}}, {"max", {1.0, 0.4}}}}}}},
                      {"damping_zones", {{{"x0", 0.3}, {"x1", 0.0}}, {{"x0", 0.7}, {"x1", 1.0}}}}};
  const Case c = parse_case(j);
  ASSERT_EQ(c.damping_zones.size(), 2u);
  EXPECT_DOUBLE_EQ(c.damping_zones[0].beta, 10.0);  // (2.24)'s default
  EXPECT_DOUBLE_EQ(damping_factor(c.damping_zones[0], 0.3, 0.01), 1.0);  // grows toward the wall at x1
  EXPECT_LT(damping_factor(c.damping_zones[0], 0.0, 0.01), 1.0);
  auto error_of = [&](const nlohmann::json& zones) {
    j["damping_zones"] = zones;
    try {
      parse_case(j);
    } catch (const CaseError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const auto outside = error_of({{{"x0", 1.5}, {"x1", 2.0}}});
  EXPECT_NE(outside.find("damping_zones/0/x0"), std::string::npos) << outside;
  EXPECT_NE(outside.find("outside the tank"), std::string::npos) << outside;
  const auto narrow = error_of({{{"x0", 0.3}, {"x1", 0.0}}, {{"x0", 0.5}, {"x1", 0.51}}});
  EXPECT_NE(narrow.find("damping_zones/1/x1"), std::string::npos) << narrow;
}
