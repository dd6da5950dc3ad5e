#include "wecopt/solver/neighbour_search.hpp"

#include <algorithm>
#include <cmath>

namespace wecopt {

void NeighbourSearch::configure(Vec2 lo, Vec2 hi, real support, real skin) {
  skin_ = skin;
  cutoff_ = support + skin;
  inv_cell_ = 1 / cutoff_;
  lo_ = lo;
  hi_ = hi;
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x - lo.x) * inv_cell_)));
  nz_ = std::max(1, static_cast<int>(std::ceil((hi.z - lo.z) * inv_cell_)));
  cell_start_.assign(static_cast<std::size_t>(nx_) * nz_ + 2, 0);
}

std::size_t NeighbourSearch::cell_of(real x, real z) const {
  const int i = std::clamp(cell_coord(x, lo_.x), 0, nx_ - 1);
  const int k = std::clamp(cell_coord(z, lo_.z), 0, nz_ - 1);
  return static_cast<std::size_t>(k) * nx_ + i;
}

void NeighbourSearch::rebuild(ParticleSet& p) {
  const std::size_t n = p.size(), ncell = static_cast<std::size_t>(nx_) * nz_;
  cell_.resize(n);
  order_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    cell_[i] = p.kind[i] == ParticleKind::lost ? static_cast<std::uint32_t>(ncell) : cell_of(p.x[i], p.z[i]);

  // Counting sort by cell: stable, O(N + cells).
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_[i] + 1];
  for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c) cell_start_[c + 1] += cell_start_[c];
  for (std::size_t i = 0; i < n; ++i) order_[cell_start_[cell_[i]]++] = static_cast<std::uint32_t>(i);
  for (std::size_t c = cell_start_.size() - 1; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;
  p.permute(order_);

  count_.resize(n);
  const real rc2 = cutoff_ * cutoff_;
  for (;;) {
    list_.resize(n * stride_);
    std::uint32_t longest = 0;
#pragma omp parallel for schedule(static) reduction(max : longest)
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t m = 0;
      if (p.kind[i] != ParticleKind::lost) {
        // Walls and bodies see only the fluid: their pressure comes from it
        // (Adami et al. 2012) and a body's load is the fluid's reaction.
        const bool solid = p.kind[i] == ParticleKind::wall || p.kind[i] == ParticleKind::body;
        const real xi = p.x[i], zi = p.z[i];
        std::uint32_t* row = &list_[i * stride_];
        for_each_candidate({xi, zi}, [&](std::uint32_t j) {
          if (j == i) return;
          if (solid && p.kind[j] != ParticleKind::fluid) return;
          const real dx = xi - p.x[j], dz = zi - p.z[j];
          if (dx * dx + dz * dz >= rc2) return;
          if (m < stride_) row[m] = j;
          ++m;
        });
      }
      count_[i] = std::min<std::uint32_t>(m, static_cast<std::uint32_t>(stride_));
      longest = std::max(longest, m);
    }
    if (longest <= stride_) break;
    stride_ = longest + longest / 4;  // a denser packing than expected: grow once and redo
  }
  x_built_ = p.x;
  z_built_ = p.z;
  ++rebuilds_;
}

bool NeighbourSearch::needs_rebuild(const ParticleSet& p) const {
  const std::size_t n = p.size();
  if (x_built_.size() != n) return true;
  real worst = 0;
#pragma omp parallel for schedule(static) reduction(max : worst)
  for (std::size_t i = 0; i < n; ++i) {
    const real dx = p.x[i] - x_built_[i], dz = p.z[i] - z_built_[i];
    worst = std::max(worst, dx * dx + dz * dz);
  }
  return 2 * std::sqrt(worst) > skin_;
}

std::size_t NeighbourSearch::bytes_per_particle() const {
  return (stride_ + 1) * sizeof(std::uint32_t) + 2 * sizeof(std::uint32_t) + 2 * sizeof(real);
}

}  // namespace wecopt
