// Each thread's range of particles: the ranges of any team tile [0, n), and
// each carries its share of the work to within one particle's weight.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "wecopt/solver/work_partition.hpp"

using namespace wecopt;

namespace {
// The ranges a team of `threads` gets, as seen from inside the region.
// Empty where the runtime gave a smaller team than asked for.
std::vector<std::pair<std::size_t, std::size_t>> ranges_of(const WorkPartition& w, int threads) {
  std::vector<std::pair<std::size_t, std::size_t>> r(threads);
  int team = 0;
#pragma omp parallel num_threads(threads)
  {
    r[omp_get_thread_num()] = w.this_thread();
#pragma omp single
    team = omp_get_num_threads();
  }
  if (team != threads) r.clear();
  return r;
}
}  // namespace

TEST(WorkPartition, RangesTileTheParticlesAndCarryEqualWork) {
  // Walls first (weight 0 in a fluid pass), then fluid with lists of 20-80.
  const std::size_t n = 10000;
  std::vector<std::uint64_t> weight(n);
  for (std::size_t i = 0; i < n; ++i) weight[i] = i < 1500 ? 0 : 20 + (i * 7919) % 61;
  WorkPartition w;
  w.balance(n, [&](std::size_t i) { return weight[i]; });
  std::uint64_t total = 0, heaviest = 0;
  for (auto v : weight) total += v, heaviest = std::max(heaviest, v);
  for (int threads = 1; threads <= 4; ++threads) {
    const auto r = ranges_of(w, threads);
    if (r.empty()) continue;
    EXPECT_EQ(r.front().first, 0u);
    EXPECT_EQ(r.back().second, n);
    for (int t = 0; t < threads; ++t) {
      if (t > 0) EXPECT_EQ(r[t].first, r[t - 1].second) << threads << " threads, range " << t;
      std::uint64_t work = 0;
      for (std::size_t i = r[t].first; i < r[t].second; ++i) work += weight[i];
      const double share = static_cast<double>(total) / threads;
      EXPECT_NEAR(static_cast<double>(work), share, static_cast<double>(heaviest)) << threads << " threads, range " << t;
    }
  }
}

TEST(WorkPartition, AnUnbalancedPartitionGivesEmptyRanges) {
  WorkPartition w;
  for (const auto& [first, end] : ranges_of(w, 2)) EXPECT_EQ(first, end);
}
