// The pieces under the solve: the exact panel integrals, the closed fluid
// boundary they are summed over, and the wetted section cut from a body.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "potential_flow/fluid_boundary.hpp"
#include "potential_flow/panel_integrals.hpp"
#include "sections.hpp"

namespace wecopt::potential_flow {
namespace {

// The panel integrals by brute force: 20000-point midpoint sums.
PanelInfluence by_quadrature(const Panel& p, Vec2 at) {
  const int n = 20000;
  PanelInfluence f;
  const double h = p.length() / n;
  for (int i = 0; i < n; ++i) {
    const Vec2 q = p.start + (p.end - p.start) * ((i + 0.5) / n);
    const Vec2 d = q - at;
    f.log_r += 0.5 * std::log(norm2(d)) * h;
    f.dlog_r_dn += dot(d, p.outward_normal()) / norm2(d) * h;
  }
  return f;
}

TEST(PanelIntegrals, MatchQuadratureOnBothSidesAndNearThePanel) {
  const Panel p{{0.3, -0.2}, {1.1, 0.4}};
  for (Vec2 at : {Vec2{2.0, 1.5}, Vec2{0.5, 0.5}, Vec2{0.9, -0.2}, Vec2{0.7, 0.1} + Vec2{0.03, -0.04}}) {
    const PanelInfluence exact = panel_influence(p, at, false), sum = by_quadrature(p, at);
    EXPECT_NEAR(exact.log_r, sum.log_r, 1e-6) << at.x << "," << at.z;
    EXPECT_NEAR(exact.dlog_r_dn, sum.dlog_r_dn, 1e-5) << at.x << "," << at.z;
  }
  // On the panel itself: the log singularity integrates to l (ln(l/2) - 1).
  const double l = p.length();
  EXPECT_NEAR(panel_influence(p, p.midpoint(), true).log_r, l * (std::log(l / 2) - 1), 1e-12);
  EXPECT_EQ(panel_influence(p, p.midpoint(), true).dlog_r_dn, 0.0);
}

// Gauss: the normal derivative of ln r summed over a closed boundary is
// pi at a point where the boundary is smooth (a panel's midpoint). This
// holds for the whole mesh only if the fluid boundary is closed, walked
// counter-clockwise, and every normal points out of the fluid.
TEST(FluidBoundary, IsClosedAndWalkedWithTheFluidOnTheLeft) {
  const FloatingSection s = test::floating(test::box(0.5, 0.11), 1.1);
  const FluidBoundary b = fluid_boundary(s, 3.4 / 30, 8.0, {});
  for (std::size_t i = 0; i < b.panels.size(); ++i) {
    EXPECT_LT(norm(b.panels[i].end - b.panels[(i + 1) % b.panels.size()].start), 1e-12) << i;
    double angle = 0;
    for (std::size_t j = 0; j < b.panels.size(); ++j)
      angle += panel_influence(b.panels[j], b.panels[i].midpoint(), i == j).dlog_r_dn;
    EXPECT_NEAR(angle, std::numbers::pi, 1e-9) << "panel " << i;
  }
}

TEST(WettedSection, OfABoxIsItsSubmergedRectangle) {
  const WettedSection w = wetted_section(test::box(0.5, 0.11, 0.11));
  EXPECT_NEAR(w.area, 0.5 * 0.11, 1e-15);
  EXPECT_NEAR(w.waterplane_breadth(), 0.5, 1e-15);
  EXPECT_NEAR(w.draft, 0.11, 1e-15);
  EXPECT_NEAR(w.centre_of_buoyancy.x, 0.0, 1e-15);
  EXPECT_NEAR(w.centre_of_buoyancy.z, -0.055, 1e-15);
  ASSERT_EQ(w.contour.size(), 4u);  // right waterline, the two keel corners, left waterline
  EXPECT_GT(w.contour.front().x, w.contour.back().x);
}

TEST(WettedSection, SameForEitherOrientationOfThePolygon) {
  auto p = test::box(0.3, 0.1);
  const WettedSection a = wetted_section(p);
  std::reverse(p.begin(), p.end());
  const WettedSection b = wetted_section(p);
  ASSERT_EQ(a.contour.size(), b.contour.size());
  for (std::size_t i = 0; i < a.contour.size(); ++i) EXPECT_LT(norm(a.contour[i] - b.contour[i]), 1e-15);
}

TEST(WettedSection, RefusesADryASubmergedAndATwoPieceBody) {
  EXPECT_THROW(wetted_section({{0, 0.1}, {1, 0.1}, {1, 0.5}, {0, 0.5}}), std::invalid_argument);
  EXPECT_THROW(wetted_section({{0, -0.5}, {1, -0.5}, {1, -0.1}, {0, -0.1}}), std::invalid_argument);
  // A catamaran: two hulls joined above the water.
  const std::vector<Vec2> catamaran{{0, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {0.4, 0.1},
                                    {0.4, -0.1}, {0.5, -0.1}, {0.5, 0.2}, {0, 0.2}};
  try {
    wetted_section(catamaran);
    ADD_FAILURE() << "a two-piece wetted part was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 pieces"), std::string::npos) << e.what();
  }
}

TEST(FrequencySolve, RefusesADraftToTheBedAndAWaveTheMeshCannotHoldSayingWhichWayToGo) {
  EXPECT_THROW(solve_frequency(test::floating(test::box(0.3, 0.4), 0.4), 5.0, 1000, 9.81), std::invalid_argument);
  Discretisation few;
  few.max_panels = 200;
  try {
    solve_frequency(test::floating(test::box(0.3, 0.1), 0.4), 2 * std::numbers::pi / 0.3, 1000, 9.81, few);
    ADD_FAILURE() << "a 0.14 m wave on 200 panels was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("4 or more free-surface panels per wavelength"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("use a longer period"), std::string::npos) << e.what();
  }
  try {
    solve_frequency(test::floating(test::box(0.3, 0.1), 0.4), 2 * std::numbers::pi / 100.0, 1000, 9.81, few);
    ADD_FAILURE() << "a 200 m wave on 200 panels was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("use a shorter period"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wecopt::potential_flow
