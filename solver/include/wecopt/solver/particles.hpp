#pragma once
// Particle storage as a structure of arrays: the hot loops stream through
// one array at a time, and a cell sort permutes all of them together.
#include <cstdint>
#include <vector>

#include "wecopt/solver/vec2.hpp"

namespace wecopt {

enum class ParticleKind : std::uint8_t { fluid = 0, wall = 1, body = 2, lost = 3 };

struct ParticleSet {
  // State integrated in time.
  std::vector<real> x, z;      // position
  std::vector<real> u, w;      // velocity (horizontal, vertical)
  std::vector<real> rho;       // density
  // Derived every evaluation.
  std::vector<real> p;         // pressure (2.3); Adami pressure on walls
  std::vector<real> vol;       // V_i = 1 / sum_j W_ij
  std::vector<real> ax, az;    // acceleration (2.10)
  std::vector<real> drho;      // density rate (2.9)
  std::vector<real> b11, b12, b21, b22;  // CSPH correction B_i = alpha_i^-1 (2.8)
  std::vector<real> du, dw;    // velocity variance (2.12), used by VFS and APD
  std::vector<std::uint16_t> neighbours;  // neighbour count inside the support
  std::vector<std::uint8_t> free_surface;
  // Identity.
  std::vector<ParticleKind> kind;
  std::vector<std::int32_t> group;  // wall index, body index, or -1 for fluid
  std::vector<std::int32_t> id;     // stable over sorting
  std::vector<real> x0, z0;         // position at t = 0 (moving walls follow it)
  std::vector<real> kernel_mass;    // rho V at t = 0, fluid (numerics.density_relaxation_time)
  // Predictor-corrector start-of-step copies.
  std::vector<real> x_n, z_n, u_n, w_n, rho_n;

  std::size_t size() const { return x.size(); }
  std::size_t count(ParticleKind k) const;
  void resize(std::size_t n);
  void add(ParticleKind k, int grp, Vec2 r, real density);
  // Applies `order` (new index -> old index) to every array.
  void permute(const std::vector<std::uint32_t>& order);
  std::size_t bytes_per_particle() const;

 private:
  // Reused by permute so a re-sort allocates nothing once sizes settle.
  std::vector<real> scratch_real_;
  std::vector<std::int32_t> scratch_int_;
  std::vector<std::uint16_t> scratch_u16_;
  std::vector<std::uint8_t> scratch_u8_;
  std::vector<ParticleKind> scratch_kind_;
};

}  // namespace wecopt
