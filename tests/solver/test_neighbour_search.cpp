// The cell-linked Verlet lists hold exactly the pairs a brute-force search
// finds, and their padding lies beyond the cutoff.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "wecopt/solver/neighbour_search.hpp"

using namespace wecopt;

TEST(NeighbourSearch, EqualsBruteForceOnRandomParticles) {
  ParticleSet p;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> ux(0, 1.0), uz(0, 0.5);
  for (int i = 0; i < 3000; ++i) p.add(i % 7 == 0 ? ParticleKind::wall : ParticleKind::fluid, -1, {ux(rng), uz(rng)}, 1000);
  const double support = 0.04, skin = 0.006;
  NeighbourSearch s;
  s.configure({0, 0}, {1.0, 0.5}, support, skin);
  s.rebuild(p);
  const double rc2 = (support + skin) * (support + skin);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::set<std::uint32_t> expected, got(s.list(i), s.list(i) + s.count(i));
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (i == j) continue;
      if (p.kind[i] == ParticleKind::wall && p.kind[j] == ParticleKind::wall) continue;
      const double dx = p.x[i] - p.x[j], dz = p.z[i] - p.z[j];
      if (dx * dx + dz * dz < rc2) expected.insert(static_cast<std::uint32_t>(j));
    }
    ASSERT_EQ(got, expected) << "particle " << i;
    pairs += expected.size();
  }
  EXPECT_GT(pairs, 10000u);
  // Sorted by cell: ids are permuted, positions moved with them.
  std::vector<std::int32_t> ids = p.id;
  std::sort(ids.begin(), ids.end());
  for (std::size_t i = 0; i < ids.size(); ++i) ASSERT_EQ(ids[i], static_cast<std::int32_t>(i));
}

TEST(NeighbourSearch, RebuildOnlyAfterHalfTheSkin) {
  ParticleSet p;
  for (int i = 0; i < 10; ++i) p.add(ParticleKind::fluid, -1, {0.1 + 0.01 * i, 0.1}, 1000);
  NeighbourSearch s;
  s.configure({0, 0}, {1, 1}, 0.04, 0.01);
  s.rebuild(p);
  EXPECT_FALSE(s.needs_rebuild(p));
  p.x[3] += 0.004;
  EXPECT_FALSE(s.needs_rebuild(p));
  p.x[3] += 0.002;
  EXPECT_TRUE(s.needs_rebuild(p));
}

namespace {
// n random particles in [0, 1] x [0, 0.5], every seventh a wall.
ParticleSet random_particles(int n) {
  ParticleSet p;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0, 1.0), uz(0, 0.5);
  for (int i = 0; i < n; ++i) p.add(i % 7 == 0 ? ParticleKind::wall : ParticleKind::fluid, -1, {ux(rng), uz(rng)}, 1000);
  return p;
}
}  // namespace

TEST(NeighbourSearch, PaddingIsAWallBeyondTheCutoffUpToAMultipleOfEight) {
  ParticleSet p = random_particles(3000);
  const double support = 0.04, skin = 0.006, rc = support + skin;
  NeighbourSearch s;
  s.configure({0, 0}, {1.0, 0.5}, support, skin);
  s.rebuild(p);
  std::size_t padded_lists = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::uint32_t m = s.count(i), padded = s.padded_count(i);
    ASSERT_GE(padded, m);
    ASSERT_LE(padded, s.stride());
    if (padded == m) continue;
    ASSERT_EQ(padded % NeighbourSearch::kListPad, 0u) << "particle " << i;
    ASSERT_LT(padded - m, NeighbourSearch::kListPad);
    for (std::uint32_t a = m; a < padded; ++a) {
      const std::uint32_t j = s.list(i)[a];
      ASSERT_EQ(p.kind[j], ParticleKind::wall);
      const double dx = p.x[i] - p.x[j], dz = p.z[i] - p.z[j];
      ASSERT_GE(dx * dx + dz * dz, rc * rc) << "particle " << i << " padded with " << j;
    }
    ++padded_lists;
  }
  // Only lists already a multiple of 8 long go unpadded here: the tank is
  // wide enough for a far wall everywhere.
  EXPECT_GT(padded_lists, p.size() * 3 / 4);
}

TEST(NeighbourSearch, ListsLongerThanTheFirstStrideAreComplete) {
  // About 120 neighbours each: past the first stride of 64, so the build is
  // redone with a longer one, and no list may keep an overwritten entry.
  ParticleSet p = random_particles(3000);
  const double support = 0.07, skin = 0.01, rc2 = (support + skin) * (support + skin);
  NeighbourSearch s;
  s.configure({0, 0}, {1.0, 0.5}, support, skin);
  s.rebuild(p);
  EXPECT_GT(s.stride(), 64u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::set<std::uint32_t> expected, got(s.list(i), s.list(i) + s.count(i));
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (i == j || (p.kind[i] == ParticleKind::wall && p.kind[j] != ParticleKind::fluid)) continue;
      const double dx = p.x[i] - p.x[j], dz = p.z[i] - p.z[j];
      if (dx * dx + dz * dz < rc2) expected.insert(static_cast<std::uint32_t>(j));
    }
    ASSERT_EQ(got, expected) << "particle " << i;
  }
}
