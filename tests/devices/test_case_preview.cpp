// The geometry preview (geometry_svg, shared by `wecopt preview` and the
// service) draws exactly the particles a device run starts with.
#include <gtest/gtest.h>

#include "device_cases.hpp"
#include "wecopt/solver/geometry_svg.hpp"
#include "wecopt/solver/simulation.hpp"

using namespace wecopt;

namespace {
std::size_t occurrences(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST(CasePreview, DrawsEveryInitialParticleAndWallOfADevice) {
  auto j = owc_case_json(1.0, {{"front_wall_x", 50}, {"toe_x", 42.5}, {"tank_length", 60}, {"wall_thickness", 2.0},
                               {"paddle", {{"motion", {{"type", "translation"}, {"amplitude", {1.0, 0}}, {"period", 8}}}}}});
  j["gauges"] = {{{"name", "incident"}, {"x", 20.0}}};
  const Case c = parse_device_case(j);
  GeometrySvgOptions o;
  o.width_px = 1200;
  GeometrySvgCounts n;
  const std::string svg = geometry_svg(c, o, &n);
  const Simulation sim(c);
  const auto& p = sim.particles();
  ASSERT_TRUE(n.particles_drawn);
  EXPECT_EQ(n.fluid, p.count(ParticleKind::fluid));
  EXPECT_EQ(n.fixed_wall + n.moving_wall, p.count(ParticleKind::wall));
  EXPECT_GT(n.moving_wall, 0u);  // the paddle
  EXPECT_EQ(occurrences(svg, "<circle"), p.size());
  EXPECT_EQ(occurrences(svg, "<polyline"), c.walls.size());
  EXPECT_EQ(occurrences(svg, ">incident</text>"), 1u);
  EXPECT_EQ(svg.rfind("</svg>"), svg.size() - 6);
}

TEST(CasePreview, WorksForACaseWithoutADevice) {
  const nlohmann::json j = {{"name", "box"},
                            {"dx", 0.05},
                            {"end_time", 1.0},
                            {"tank", {{"length", 1.0}, {"height", 0.6}}},
                            {"fluid_regions", {{{"rectangle", {{"min", {0, 0}}, {"max", {1.0, 0.4}}}}}}}};
  GeometrySvgCounts n;
  const std::string svg = geometry_svg(parse_device_case(j), {}, &n);
  EXPECT_EQ(n.fluid, 20u * 8u);  // 1.0 x 0.4 at dx = 0.05
  EXPECT_EQ(n.moving_wall, 0u);
  EXPECT_NE(svg.find("dx = 0.05 m: 160 fluid"), std::string::npos);
}
