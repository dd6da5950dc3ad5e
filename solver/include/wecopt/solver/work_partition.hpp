#pragma once
// Contiguous ranges of particles, one per OpenMP thread, of equal work.
//
// Why not `schedule(dynamic)`: each pass writes its own particles' fields
// and the next pass reads them as neighbours. With dynamic chunks a
// particle changes thread from pass to pass and its cache lines travel
// between the cores every time; with fixed ranges only the particles near
// a range boundary do. On the 2-vCPU machines of docs/performance.md the
// dynamic schedule cost 10 % of the sweeps on 2 threads. Why weighted and
// not `schedule(static)`: walls list only the fluid and the fluid passes
// skip them, so equal counts of particles are unequal work.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <omp.h>

namespace wecopt {

class WorkPartition {
 public:
  // weight(i) >= 0 is particle i's share of the work of the passes that use
  // this partition; recomputed whenever the particles are re-sorted.
  template <class Weight>
  void balance(std::size_t n, Weight&& weight) {
    prefix_.resize(n + 1);
    prefix_[0] = 0;
    for (std::size_t i = 0; i < n; ++i) prefix_[i + 1] = prefix_[i] + weight(i);
  }

  // The calling thread's range [first, second) inside a parallel region:
  // the ranges of a team tile [0, n) whatever its size.
  std::pair<std::size_t, std::size_t> this_thread() const {
    const auto t = static_cast<std::uint64_t>(omp_get_thread_num());
    const auto threads = static_cast<std::uint64_t>(omp_get_num_threads());
    return {cut(t, threads), cut(t + 1, threads)};
  }

  std::size_t size() const { return prefix_.empty() ? 0 : prefix_.size() - 1; }

 private:
  std::size_t cut(std::uint64_t t, std::uint64_t threads) const {
    const std::size_t n = size();
    if (t == 0 || n == 0) return 0;
    if (t >= threads) return n;
    const std::uint64_t target = prefix_.back() * t / threads;
    return static_cast<std::size_t>(std::lower_bound(prefix_.begin(), prefix_.end(), target) - prefix_.begin());
  }

  std::vector<std::uint64_t> prefix_;  // prefix_[i]: the work of particles [0, i)
};

}  // namespace wecopt
