// The optional random displacement of the fluid's initial lattice
// (case field "initial_perturbation"): what an ensemble of runs is made of.
// Bands: the offsets are uniform in [-a, a] dx per coordinate, so none may
// exceed a dx, and over the ~1,500 particles of this case the largest is
// within 1 % of a dx with near certainty (the chance that all 3,000 offsets
// miss the outer 1 % of the range is 0.99^3000, about 1e-13).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "test_helpers.hpp"
#include "wecopt/solver/error.hpp"
#include "wecopt/solver/simulation.hpp"

using namespace wecopt;

namespace {

constexpr double dx = 0.02;

nlohmann::json column(const nlohmann::json* perturbation) {
  auto j = dam_break_onto_beach(nlohmann::json::object(), 0.1);
  if (perturbation) j["initial_perturbation"] = *perturbation;
  return j;
}

// Fluid positions by particle id, as the simulation starts (it sorts its
// particles by cell, ids stay with them).
std::map<int, Vec2> fluid_positions(const Case& c) {
  const Simulation sim(c);
  const auto& p = sim.particles();
  std::map<int, Vec2> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::fluid) out[p.id[i]] = {p.x[i], p.z[i]};
  return out;
}

// Largest offset of any coordinate from the nearest lattice point ((i + 1/2) dx).
double largest_offset(const std::map<int, Vec2>& r) {
  double worst = 0;
  for (const auto& [id, q] : r)
    for (double v : {q.x, q.z}) worst = std::max(worst, std::abs(v / dx - 0.5 - std::round(v / dx - 0.5)) * dx);
  return worst;
}

}  // namespace

TEST(InitialPerturbation, WithoutItTheFluidSitsOnTheLatticeAndTheCaseHashIsUnchanged) {
  const Case c = parse_case(column(nullptr));
  EXPECT_FALSE(c.canonical.contains("initial_perturbation"));
  EXPECT_LT(largest_offset(fluid_positions(c)), 1e-12);
}

TEST(InitialPerturbation, TheSameSeedGivesTheSameParticlesAndAnotherSeedOthers) {
  const double a = 1e-3;
  const nlohmann::json one = {{"amplitude", a}, {"seed", 1}}, two = {{"amplitude", a}, {"seed", 2}};
  const Case c1 = parse_case(column(&one)), c2 = parse_case(column(&two));
  EXPECT_TRUE(c1.canonical.contains("initial_perturbation"));
  EXPECT_NE(canonical_hash(c1.canonical), canonical_hash(c2.canonical));
  EXPECT_NE(canonical_hash(c1.canonical), canonical_hash(parse_case(column(nullptr)).canonical));

  const auto r1 = fluid_positions(c1), again = fluid_positions(c1), r2 = fluid_positions(c2);
  ASSERT_EQ(r1.size(), r2.size());
  std::size_t differ = 0;
  for (const auto& [id, q] : r1) {
    EXPECT_EQ(q.x, again.at(id).x);
    EXPECT_EQ(q.z, again.at(id).z);
    differ += q.x != r2.at(id).x || q.z != r2.at(id).z;
  }
  EXPECT_EQ(differ, r1.size());
  for (const auto* r : {&r1, &r2}) {
    const double worst = largest_offset(*r);
    EXPECT_LE(worst, a * dx * (1 + 1e-9));
    EXPECT_GT(worst, 0.99 * a * dx);
  }
}

TEST(InitialPerturbation, AnAmplitudeOutOfRangeIsRefusedByName) {
  const nlohmann::json big = {{"amplitude", 0.05}, {"seed", 1}};
  try {
    parse_case(column(&big));
    FAIL() << "an amplitude of 0.05 dx was accepted";
  } catch (const CaseError& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].field, "/initial_perturbation/amplitude");
    EXPECT_NE(e.errors()[0].message.find("0.01"), std::string::npos) << e.errors()[0].message;
  }
}
