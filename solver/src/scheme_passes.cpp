// The three neighbour passes of one evaluation of the scheme (chapter 2):
// volumes and wall pressure, the CSPH correction, then continuity and
// momentum. Each pass writes only to its own particle i: no atomics.
#include <cmath>

#include "wecopt/solver/simulation.hpp"

namespace wecopt {

// Fluid: V_i = 1 / sum_j W_ij, self included, and the neighbour count.
// Walls: pressure from the surrounding fluid (Adami, Hu & Adams 2012,
// J. Comput. Phys. 231, eq. 27), density by the inverse equation of state.
void Simulation::volume_pass() {
  const std::size_t n = p_.size();
  const real w0 = kernel_.value(0), support2 = kernel_.support() * kernel_.support();
  const Vec2 g = case_.gravity;
  double count_sum = 0;
  std::size_t fluid = 0;
#pragma omp parallel for schedule(static) reduction(+ : count_sum, fluid)
  for (std::size_t i = 0; i < n; ++i) {
    const ParticleKind k = p_.kind[i];
    if (k == ParticleKind::lost) continue;
    const real xi = p_.x[i], zi = p_.z[i];
    const std::uint32_t* nb = search_.list(i);
    const std::uint32_t m = search_.count(i);
    if (k == ParticleKind::fluid) {
      real sum = w0;
      std::uint32_t inside = 0;
      for (std::uint32_t a = 0; a < m; ++a) {
        const std::uint32_t j = nb[a];
        const real dx = xi - p_.x[j], dz = zi - p_.z[j], r2 = dx * dx + dz * dz;
        if (r2 >= support2) continue;
        sum += kernel_.value(std::sqrt(r2));
        ++inside;
      }
      p_.vol[i] = 1 / sum;
      p_.neighbours[i] = static_cast<std::uint16_t>(std::min<std::uint32_t>(inside, 65535));
      count_sum += inside;
      ++fluid;
    } else {
      real sum = 0, sp = 0, srx = 0, srz = 0;
      for (std::uint32_t a = 0; a < m; ++a) {
        const std::uint32_t j = nb[a];
        if (p_.kind[j] != ParticleKind::fluid) continue;
        const real dx = xi - p_.x[j], dz = zi - p_.z[j], r2 = dx * dx + dz * dz;
        if (r2 >= support2) continue;
        const real wij = kernel_.value(std::sqrt(r2));
        sum += wij;
        sp += p_.p[j] * wij;
        srx += p_.rho[j] * dx * wij;
        srz += p_.rho[j] * dz * wij;
      }
      real pw = 0;
      if (sum > 0) pw = std::max<real>(0, (sp + (g.x - p_.ax[i]) * srx + (g.z - p_.az[i]) * srz) / sum);
      p_.p[i] = pw;
      p_.rho[i] = eos_.density(pw);
      p_.vol[i] = mass_ / p_.rho[i];
    }
  }
  mean_neighbours_ = fluid > 0 ? count_sum / fluid : 0;
}

// alpha_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij (2.8); the corrected
// kernel gradient is alpha_i^-T grad_i W_ij, stored as b = alpha^-T. Where
// alpha is near-singular (free surface, few neighbours) b = I.
void Simulation::correction_pass() {
  const std::size_t n = p_.size();
  const real support2 = kernel_.support() * kernel_.support();
  const real min_det = case_.numerics.csph_min_det;
  const std::uint32_t min_nb = static_cast<std::uint32_t>(case_.numerics.csph_min_neighbours);
  const real surface_count = case_.numerics.free_surface_ratio * mean_neighbours_;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.kind[i] != ParticleKind::fluid) continue;
    const real xi = p_.x[i], zi = p_.z[i];
    const std::uint32_t* nb = search_.list(i);
    const std::uint32_t m = search_.count(i);
    real a11 = 0, a12 = 0, a21 = 0, a22 = 0;
    for (std::uint32_t a = 0; a < m; ++a) {
      const std::uint32_t j = nb[a];
      const real dx = xi - p_.x[j], dz = zi - p_.z[j], r2 = dx * dx + dz * dz;
      if (r2 >= support2 || r2 == 0) continue;
      const real r = std::sqrt(r2);
      const real f = p_.vol[j] * kernel_.derivative(r) / r;  // grad W = f_ij r_ij / V_j
      // (r_j - r_i) = -(dx, dz)
      a11 -= dx * f * dx, a12 -= dx * f * dz;
      a21 -= dz * f * dx, a22 -= dz * f * dz;
    }
    p_.free_surface[i] = p_.neighbours[i] < surface_count;
    const real det = a11 * a22 - a12 * a21;
    if (det > min_det && p_.neighbours[i] >= min_nb) {
      // alpha^-1 = [a22 -a12; -a21 a11] / det; store its transpose.
      p_.b11[i] = a22 / det, p_.b12[i] = -a21 / det;
      p_.b21[i] = -a12 / det, p_.b22[i] = a11 / det;
    } else {
      p_.b11[i] = 1, p_.b12[i] = 0, p_.b21[i] = 0, p_.b22[i] = 1;
    }
  }
}

// The viscous coefficient K nu rho0 of (2.10). An optional artificial
// viscosity enters as the viscosity it is equivalent to,
// nu_a = alpha h c0 / (2 (n + 2)) (Monaghan 2005, Rep. Prog. Phys. 68); the
// thesis' scheme has alpha = 0. The body coupling uses the same value.
real Simulation::viscous_coefficient() const {
  const real nu = case_.fluid.nu + case_.numerics.artificial_viscosity * kernel_.h() * eos_.c0 / 8;
  return case_.numerics.viscosity_K * nu * eos_.rho0;
}

// Continuity (2.9) and momentum (2.10) with the corrected gradient.
void Simulation::rates_pass() {
  const std::size_t n = p_.size();
  const real support2 = kernel_.support() * kernel_.support();
  const real eta2 = 0.01 * kernel_.h() * kernel_.h();
  const real visc = viscous_coefficient();
  const Vec2 g = case_.gravity;
  // Optional density diffusion (delta-SPH, Molteni & Colagrossi 2009) with
  // the hydrostatic part removed (Fourtakas et al. 2019, Comput. Fluids 190):
  // off by default, the thesis' scheme has none.
  const real delta = case_.numerics.delta_sph * kernel_.h() * eos_.c0 * 2;
  const real hydro = eos_.rho0 * -g.z / (eos_.c0 * eos_.c0);
  real accel_max2 = 0;
#pragma omp parallel for schedule(static) reduction(max : accel_max2)
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.kind[i] != ParticleKind::fluid) continue;
    const real xi = p_.x[i], zi = p_.z[i], ui = p_.u[i], wi = p_.w[i], rhoi = p_.rho[i];
    const real pi_rho2 = p_.p[i] / (rhoi * rhoi);
    const real b11 = p_.b11[i], b12 = p_.b12[i], b21 = p_.b21[i], b22 = p_.b22[i];
    const std::uint32_t* nb = search_.list(i);
    const std::uint32_t m = search_.count(i);
    real div = 0, fpx = 0, fpz = 0, fvx = 0, fvz = 0, diffusion = 0;
    for (std::uint32_t a = 0; a < m; ++a) {
      const std::uint32_t j = nb[a];
      const real dx = xi - p_.x[j], dz = zi - p_.z[j], r2 = dx * dx + dz * dz;
      if (r2 >= support2 || r2 == 0) continue;
      const real r = std::sqrt(r2);
      const real f = kernel_.derivative(r) / r;
      const real gx = (b11 * dx + b12 * dz) * f, gz = (b21 * dx + b22 * dz) * f;  // B_i . grad_i W_ij
      const real vj = p_.vol[j];
      const real uij = ui - p_.u[j], wij = wi - p_.w[j];
      div += vj * (uij * gx + wij * gz);
      const real pres = vj * (pi_rho2 + p_.p[j] / (p_.rho[j] * p_.rho[j]));
      fpx += pres * gx, fpz += pres * gz;
      const real vis = vj * (uij * dx + wij * dz) / (r2 + eta2);
      fvx += vis * gx, fvz += vis * gz;
      if (delta > 0 && p_.kind[j] == ParticleKind::fluid) {
        const real rho_t = (p_.rho[j] - rhoi) - hydro * dz;  // rho_j^H - rho_i^H = rho0 g (z_i - z_j) / c0^2
        diffusion -= vj * rho_t * f;                          // (r_j - r_i) . grad_i W_ij / r^2 = -f
      }
    }
    p_.drho[i] = rhoi * div + delta * diffusion;                 // (2.9)
    const real ax = -rhoi * fpx + visc / rhoi * fvx + g.x;       // (2.10)
    const real az = -rhoi * fpz + visc / rhoi * fvz + g.z;
    p_.ax[i] = ax, p_.az[i] = az;
    accel_max2 = std::max(accel_max2, ax * ax + az * az);
  }
  max_accel_ = std::sqrt(accel_max2);
}

}  // namespace wecopt
