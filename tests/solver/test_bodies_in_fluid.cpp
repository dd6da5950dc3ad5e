// Rigid bodies coupled to the fluid: Archimedes, the hinge, the hydrostatic
// roll moment, momentum exchange, and the PTO power of a small point
// absorber. Coarse and short.
#include <unistd.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "wecopt/solver/error.hpp"
#include "wecopt/solver/results_file.hpp"
#include "wecopt/solver/run.hpp"
#include "wecopt/solver/simulation.hpp"

namespace wecopt {
namespace {

using nlohmann::json;

json box_json(double x0, double z0, double w, double h) {
  return {{"min", {x0, z0}}, {"max", {x0 + w, z0 + h}}};
}

// A 0.6 m x 0.3 m tank of still water with one body.
json tank_with(const json& body, double dx, double end_time) {
  return {{"name", "body_tank"},
          {"dx", dx},
          {"end_time", end_time},
          {"write_snapshots", false},
          {"tank", {{"length", 0.6}, {"height", 0.5}}},
          {"fluid_regions", {{{"rectangle", box_json(0, 0, 0.6, 0.3)}}}},
          {"bodies", {body}}};
}

TEST(BodiesInFluid, FloatsAtTheDraftItsDensityGives) {
  // A 0.2 m x 0.1 m box of density 500 floats with half its height under
  // water (Archimedes): draft T = 0.05 m. Released 1 cm high, it must
  // settle there. The still-water level h follows from the water's area,
  // N dx^2, and the box's submerged part: h L = N dx^2 + B T. (The surface
  // itself is not measured: the still-tank noise of the thesis' scheme
  // lifts the surface particles at the side walls, docs/solver.md "Known
  // behaviour".) dx = 0.02, 5 particles over the box's height; artificial
  // viscosity 0.05 damps that noise and the heave oscillation.
  const double dx = 0.02, L = 0.6, B = 0.2, T = 0.05;
  json c = tank_with({{"name", "box"}, {"rectangle", box_json(0.2, 0.26, B, 0.1)}, {"density", 500}, {"dof", "heave"}},
                     dx, 1.5);
  c["numerics"] = {{"artificial_viscosity", 0.05}};
  Simulation sim(parse_case(c));
  const double h = (static_cast<double>(sim.fluid_count()) * dx * dx + B * T) / L;
  const double centre_expected = h - T + 0.05;
  // The mean over the last 0.75 s, about one heave period (0.77 s measured).
  double sum = 0;
  int samples = 0;
  while (sim.time() < 1.5) {
    sim.advance();
    if (sim.time() > 0.75) sum += sim.bodies()[0].centre_of_mass().z, ++samples;
  }
  const double centre = sum / samples;
  // Tolerance 0.25 dx = 5 mm: on the lattice the body's surface is known to
  // dx / 2 (measured: 2.6 mm low).
  EXPECT_NEAR(centre, centre_expected, 0.25 * dx) << "draft " << h - (centre - 0.05) << " m, Archimedes " << T;
}

TEST(BodiesInFluid, HingedBodyKeepsItsHingeAndRollsBack) {
  json c = tank_with({{"name", "roller"},
                      {"rectangle", box_json(0.15, 0.25, 0.3, 0.1)},
                      {"density", 500},
                      {"dof", "roll"},
                      {"hinge", {0.3, 0.3}},
                      {"initial_angle_deg", 10.0}},
                     0.02, 0.3);
  Simulation sim(parse_case(c));
  const auto& b = sim.bodies()[0];
  const Vec2 hinge{0.3, 0.3};
  // Distances of every body particle to the hinge at t = 0, by id.
  std::map<int, double> arm;
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::body) arm[p.id[i]] = norm(Vec2{p.x[i], p.z[i]} - hinge);
  while (sim.time() < 0.3) sim.advance();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::body) {
      ASSERT_NEAR(norm(Vec2{p.x[i], p.z[i]} - hinge), arm.at(p.id[i]), 1e-12);
    }
  EXPECT_EQ(b.reference_point().x, hinge.x);
  EXPECT_EQ(b.reference_point().z, hinge.z);
  // Buoyancy rights the box: after 0.3 s (about a third of its period) it
  // has turned back from 10 degrees.
  EXPECT_LT(b.angle(), 10 * std::numbers::pi / 180 - 0.02);
}

// Moment of buoyancy about a hinge at the still-water line for a box tilted
// by theta: rho g A x_c of the box's part below z = hinge.z (exact polygon
// clip; the hinge is at the box's centre, so gravity on the box adds none).
double hydrostatic_roll_moment(double B, double H, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  std::vector<Vec2> box;
  for (auto [x, z] : {std::pair{-B / 2, -H / 2}, {B / 2, -H / 2}, {B / 2, H / 2}, {-B / 2, H / 2}})
    box.push_back({c * x - s * z, s * x + c * z});
  std::vector<Vec2> wet;
  for (std::size_t k = 0; k < box.size(); ++k) {
    const Vec2 a = box[k], b = box[(k + 1) % box.size()];
    if (a.z <= 0) wet.push_back(a);
    if ((a.z <= 0) != (b.z <= 0)) wet.push_back(a + (b - a) * (a.z / (a.z - b.z)));
  }
  double first_moment = 0;
  for (std::size_t k = 0; k < wet.size(); ++k) {
    const Vec2 a = wet[k], b = wet[(k + 1) % wet.size()];
    const double cr = a.x * b.z - b.x * a.z;
    first_moment += (a.x + b.x) * cr / 6;
  }
  return 1000 * 9.81 * first_moment;  // = rho g A x_c, counter-clockwise positive
}

TEST(BodiesInFluid, HeldBoxFeelsTheHydrostaticRollMoment) {
  // The roll-decay box (0.3 m x 0.1 m, hinge at its centre on the still
  // water line) held at 5 degrees by a huge inertia: the fluid's moment
  // must be buoyancy's, -1.61 N m (K = 18.5 N m/rad), before the thesis
  // scheme's particle noise grows (from about 1 s). Band 20 %: the box's
  // surface is known to dx/2 on the lattice, 3 % of its beam, and the
  // moment goes as the beam cubed (10 %); twice that for the initial
  // adjustment waves. dx = 0.02, 1.0 s, sponges at both ends.
  const double dx = 0.02, B = 0.3, H = 0.1, theta = 5 * std::numbers::pi / 180;
  json c = {{"name", "held_box"},
            {"dx", dx},
            {"end_time", 1.0},
            {"write_snapshots", false},
            {"tank", {{"length", 1.5}, {"height", 0.8}}},
            {"fluid_regions", {{{"rectangle", box_json(0, 0, 1.5, 0.5)}}}},
            {"damping_zones", {{{"x0", 0.35}, {"x1", 0.0}, {"beta", 10}}, {{"x0", 1.15}, {"x1", 1.5}, {"beta", 10}}}},
            {"bodies",
             {{{"name", "box"},
               {"rectangle", box_json(0.75 - B / 2, 0.5 - H / 2, B, H)},
               {"mass", 13.5},
               {"inertia", 1e5},
               {"dof", "roll"},
               {"hinge", {0.75, 0.5}},
               {"initial_angle_deg", 5.0}}}}};
  Simulation sim(parse_case(c));
  double sum = 0;
  int samples = 0;
  while (sim.time() < 1.0) {
    sim.advance();
    if (sim.time() > 0.3) sum += sim.bodies()[0].fluid_moment(), ++samples;
  }
  const double measured = sum / samples, exact = hydrostatic_roll_moment(B, H, theta);
  std::printf("held box at 5 deg: moment %.3f N m (exact %.3f), K = %.2f N m/rad (exact %.2f)\n", measured, exact,
              -measured / theta, -exact / theta);
  EXPECT_NEAR(sim.bodies()[0].angle(), theta, 1e-3);
  EXPECT_LT(exact, 0);
  EXPECT_NEAR(measured, exact, 0.2 * std::abs(exact)) << "K = " << -measured / theta << " N m/rad, exact " << -exact / theta;
}

TEST(BodiesInFluid, SeveralBodiesInOneCase) {
  // Two boxes placed as mirror images about the tank's middle (x = 0.3 m,
  // a lattice line): at t = 0 their loads are mirror images too.
  json c = tank_with({{"name", "left"}, {"rectangle", box_json(0.1, 0.26, 0.1, 0.1)}, {"density", 500}, {"dof", "heave"}},
                     0.02, 0.05);
  c["bodies"].push_back({{"name", "right"}, {"rectangle", box_json(0.4, 0.26, 0.1, 0.1)}, {"density", 700}, {"dof", "free"}});
  Simulation sim(parse_case(c));
  ASSERT_EQ(sim.bodies().size(), 2u);
  const auto& p = sim.particles();
  std::size_t count[2] = {0, 0};
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::body) ++count[p.group[i]];
  EXPECT_EQ(count[0], 25u);  // 5 x 5 lattice points in each 0.1 m box at dx = 0.02
  EXPECT_EQ(count[1], 25u);
  const auto &left = sim.bodies()[0], &right = sim.bodies()[1];
  EXPECT_GT(left.fluid_force().z, 0.0);  // buoyancy
  EXPECT_NEAR(left.fluid_force().z, right.fluid_force().z, 1e-9 * left.fluid_force().z);
  EXPECT_NEAR(left.fluid_force().x, -right.fluid_force().x, 1e-9 * left.fluid_force().z);
  for (int k = 0; k < 10; ++k) sim.advance();
  EXPECT_EQ(left.velocity().x, 0.0);  // heave only
  EXPECT_TRUE(std::isfinite(right.velocity().x + right.velocity().z + right.angular_velocity()));
  c["bodies"][1]["name"] = "left";
  EXPECT_THROW(parse_case(c), CaseError);
}

TEST(BodiesInFluid, FluidAndBodyExchangeMomentumWithoutLoss) {
  // No gravity, no walls near: a drop of water with a free box moving
  // through it at 0.2 m/s. The body's load is the fluid's reaction pair by
  // pair, so fluid plus body momentum may change only through the fluid's
  // own pairs. VFS is off (it does not conserve momentum, docs/solver.md),
  // and B_i = I everywhere (the CSPH gradient is not antisymmetric). The run
  // stops at 0.015 s, before the pressure wave from the box (c0 = 10 m/s)
  // reaches the drop's surface 0.25 m away: there the fluid's own pairs,
  // with V_i = 1 / sum_j W_ij, stop being antisymmetric (measured: fluid
  // plus body momentum then swings by 10 %, with or without a body).
  json c = {{"name", "isolated"},
            {"dx", 0.01},
            {"end_time", 0.015},
            {"gravity", 0.0},
            {"write_snapshots", false},
            {"numerics", {{"c0", 10.0}, {"vfs_epsilon", 0.0}, {"csph_min_neighbours", 200}}},
            {"walls", {{{"name", "far"}, {"rectangle", box_json(2.0, 2.0, 0.05, 0.05)}}}},
            {"fluid_regions", {{{"rectangle", box_json(0, 0, 0.6, 0.6)}}}},
            {"bodies", {{{"name", "box"}, {"rectangle", box_json(0.25, 0.25, 0.1, 0.1)}, {"density", 800}, {"dof", "free"}, {"initial_velocity", {0.2, 0.0}}}}}};
  Simulation sim(parse_case(c));
  auto& p = sim.mutable_particles();
  const double m = sim.case_spec().particle_mass();
  auto fluid_momentum = [&] {
    Vec2 s;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == ParticleKind::fluid) s += Vec2{p.u[i], p.w[i]} * m;
    return s;
  };
  // The body starts moving: its momentum is the whole system's.
  const RigidBody& body = sim.bodies()[0];
  const Vec2 p0 = fluid_momentum() + body.momentum();
  ASSERT_NEAR(p0.x, 0.2 * body.mass(), 1e-12);
  while (sim.time() < 0.015) sim.advance();
  const Vec2 pf = fluid_momentum(), pb = body.momentum();
  const Vec2 total = pf + pb;
  EXPECT_LT(pb.x, 0.5 * p0.x);  // the body has given most of its momentum to the fluid
  // Tolerance 0.5 % of the initial momentum (measured 0.21 %: the fluid's
  // own pairs, rho_i V_j != rho_j V_i in the compressed region).
  EXPECT_NEAR(total.x, p0.x, 0.005 * p0.x);
  EXPECT_NEAR(total.z, p0.z, 0.005 * p0.x);
}

// A small wave flume: a piston paddle (translation motion) at x = 0, a
// heaving box of density 500 at x = 0.8 m with a linear damper.
json absorber_json(double damping) {
  const double L = 1.6, d = 0.3;
  return {{"name", "small_absorber"},
          {"dx", 0.02},
          {"end_time", 2.0},
          {"output_interval", 0.5},
          {"sample_interval", 0.01},
          {"write_snapshots", false},
          {"walls",
           {{{"name", "paddle"},
             {"rectangle", box_json(-0.08, 0, 0.08, 0.5)},
             {"motion", {{"type", "translation"}, {"amplitude", {0.03, 0.0}}, {"period", 1.0}}}},
            {{"name", "flume"}, {"polyline", {{-0.1, 0.0}, {L, 0.0}, {L, 0.5}}}, {"solid_side", "right"}}}},
          {"fluid_regions", {{{"rectangle", box_json(0, 0, L, d)}}}},
          {"bodies",
           {{{"name", "buoy"},
             {"rectangle", box_json(0.7, 0.25, 0.2, 0.1)},
             {"density", 500},
             {"dof", "heave"},
             {"pto", {{"damping", damping}}},
             {"analysis", {{"from_time", 1.0}}}}}}};
}

json run_absorber(double damping, const std::string& dir) {
  std::filesystem::remove_all(dir);
  RunOptions o;
  o.out_dir = dir;
  o.checkpoint_interval = 0;
  return run_case(parse_case(absorber_json(damping)), o);
}

TEST(BodiesInFluid, DampedAbsorberTakesPositiveFinitePowerFromWaves) {
  const double b = 50;
  const std::string dir = (std::filesystem::temp_directory_path() / ("wecopt_absorber_b50_" + std::to_string(::getpid()))).string();
  const json summary = run_absorber(b, dir);
  ASSERT_EQ(summary["status"], "succeeded");
  const json& f = summary["figures"]["buoy"];
  const double p_mean = f["mean_power"];
  EXPECT_TRUE(std::isfinite(p_mean));
  // The waves move the buoy (heave amplitude about 1 cm measured) and the
  // damper takes power from it.
  EXPECT_GT(f["heave_amplitude"].get<double>(), 0.003);
  EXPECT_GT(p_mean, 0.0);
  // The record in results.h5: P = b w^2 at every sample (6.10).
  const auto series = read_all_series(dir + "/results.h5").at("buoy");
  const auto& w = series.at("w");
  const auto& power = series.at("pto_power");
  ASSERT_EQ(w.size(), power.size());
  ASSERT_GT(w.size(), 150u);
  for (std::size_t k = 0; k < w.size(); ++k) ASSERT_NEAR(power[k], b * w[k] * w[k], 1e-12 * (1 + power[k]));
}

TEST(BodiesInFluid, UndampedAbsorberTakesExactlyZeroPower) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("wecopt_absorber_b0_" + std::to_string(::getpid()))).string();
  const json summary = run_absorber(0, dir);
  const json& f = summary["figures"]["buoy"];
  EXPECT_GT(f["heave_amplitude"].get<double>(), 0.003);  // it moves
  EXPECT_EQ(f["mean_power"].get<double>(), 0.0);
  // Held by name: a range-for over a member of the temporary map would dangle.
  const auto series = read_all_series(dir + "/results.h5");
  const auto& power = series.at("buoy").at("pto_power");
  ASSERT_GT(power.size(), 150u);
  for (double p : power) ASSERT_EQ(p, 0.0);
}

}  // namespace
}  // namespace wecopt
