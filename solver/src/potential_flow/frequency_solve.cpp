// The boundary element solve of one frequency.
//
// Green's second identity with G = ln r on the closed boundary (outward
// normal n, collocation at panel midpoints where the boundary is smooth):
//   pi phi_i - sum_j D_ij phi_j + sum_j S_ij (dphi/dn)_j = 0,
// and on each part dphi/dn = alpha phi + beta:
//   free surface  alpha = omega^2 / g     (linearised kinematic + dynamic condition)
//   truncations   alpha = i k             (the outgoing propagating mode, e^{+-ikx})
//   bed           alpha = 0, beta = 0
//   hull          alpha = 0, beta = -N_j  (radiation, N out of the body: n = -N)
//                            beta = dphi_I/dN  (scattering: d(phi_I + phi_S)/dN = 0)
// With the fluid's own boundary closed by the free surface (no free-surface
// Green function) there are no irregular frequencies.
//
// Loads, with Re{. e^{-i omega t}} and the pressure p = i omega rho phi:
//   the force on the hull in mode i is -integral p N_i ds, so the radiation
//   force of a unit velocity in mode j is -i omega rho integral phi_j N_i ds
//   = i omega A_ij - B_ij, i.e.
//   A_ij = -rho Re integral phi_j N_i ds,  B_ij = -rho omega Im integral phi_j N_i ds;
//   the exciting force is X_i = -i omega rho integral (phi_I + phi_S) N_i ds, and
//   Haskind's X_i = -i omega rho integral (phi_I N_i - phi_i dphi_I/dN) ds.
#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "potential_flow/fluid_boundary.hpp"
#include "potential_flow/incident_wave.hpp"
#include "wecopt/solver/field_reader.hpp"
#include "wecopt/waves/dispersion.hpp"

namespace wecopt::potential_flow {

namespace {

using cd = std::complex<double>;
constexpr cd I{0.0, 1.0};

// N_j at a hull panel: the generalised normal, out of the body.
std::array<double, mode_count> generalised_normal(const Panel& p, Vec2 axis) {
  const Vec2 N = -p.outward_normal();
  const Vec2 r = p.midpoint() - axis;
  return {N.x, N.z, r.x * N.z - r.z * N.x};
}

// The potential on one truncation boundary fitted to P Z(z): P, and the misfit.
struct ModeFit {
  cd amplitude;
  double residual = 0;
};
ModeFit fit_propagating_mode(const FluidBoundary& b, BoundaryKind side, const Eigen::VectorXcd& phi,
                             const IncidentWave& wave) {
  cd num = 0;
  double den = 0, norm_phi = 0;
  for (std::size_t j = 0; j < b.panels.size(); ++j) {
    if (b.kinds[j] != side) continue;
    const double z = wave.depth_profile(b.panels[j].midpoint().z), l = b.panels[j].length();
    num += phi(j) * z * l;
    den += z * z * l;
    norm_phi += std::norm(phi(j)) * l;
  }
  ModeFit f{num / den};
  double misfit = 0;
  for (std::size_t j = 0; j < b.panels.size(); ++j) {
    if (b.kinds[j] != side) continue;
    misfit += std::norm(phi(j) - f.amplitude * wave.depth_profile(b.panels[j].midpoint().z)) * b.panels[j].length();
  }
  f.residual = norm_phi > 0 ? std::sqrt(misfit / norm_phi) : 0.0;
  return f;
}

FluidBoundary mesh_within_limit(const FloatingSection& s, double wavelength, double distance,
                                const Discretisation& mesh) {
  double longest = wavelength / mesh.panels_per_wavelength;
  for (int attempt = 0; attempt < 12; ++attempt) {
    FluidBoundary b = fluid_boundary(s, longest, distance, mesh);
    if (static_cast<int>(b.panels.size()) <= mesh.max_panels) return b;
    longest *= 1.1 * static_cast<double>(b.panels.size()) / mesh.max_panels;
    if (wavelength / longest < 4) {
      // The body's panels are fixed; the free surface reaches `distance` (a few wavelengths) each
      // side: a short wave needs fine panels, a long one a long domain.
      const bool long_wave = distance > 50 * s.depth;
      throw std::invalid_argument("cannot mesh the fluid within max_panels = " + std::to_string(mesh.max_panels) +
                                  " at 4 or more free-surface panels per wavelength: the wavelength is " +
                                  format_number(wavelength) + " m and the truncations lie " + format_number(distance) +
                                  " m from the body; " +
                                  (long_wave ? "use a shorter period" : "use a longer period"));
    }
  }
  throw std::invalid_argument("cannot mesh the fluid within max_panels = " + std::to_string(mesh.max_panels));
}

}  // namespace

FrequencyResponse solve_frequency(const FloatingSection& section, double omega, double rho, double g,
                                  const Discretisation& mesh) {
  if (!(omega > 0)) throw std::invalid_argument("omega must be positive");
  if (!(section.wetted.draft < section.depth))
    throw std::invalid_argument("the body's draft " + format_number(section.wetted.draft) +
                                " m reaches the bed: it must be less than the water depth " +
                                format_number(section.depth) + " m");
  FrequencyResponse r;
  r.omega = omega;
  r.wave_number = waves::wave_number(omega, section.depth, g);
  r.group_velocity = waves::group_velocity(r.wave_number, section.depth, g);
  const double k = r.wave_number, wavelength = 2 * std::numbers::pi / k, nu = omega * omega / g;
  r.truncation_distance = truncation_distance(omega, section.depth, g, mesh);
  const FluidBoundary b = mesh_within_limit(section, wavelength, r.truncation_distance, mesh);
  const int n = static_cast<int>(b.panels.size());
  r.panels = n;
  const IncidentWave from_left{k, section.depth, omega, g, +1}, from_right{k, section.depth, omega, g, -1};

  Eigen::MatrixXd S(n, n);
  Eigen::MatrixXcd M(n, n);
  for (int i = 0; i < n; ++i) {
    const Vec2 p = b.panels[i].midpoint();
    for (int j = 0; j < n; ++j) {
      const PanelInfluence f = panel_influence(b.panels[j], p, i == j);
      S(i, j) = f.log_r;
      cd alpha = 0;
      if (b.kinds[j] == BoundaryKind::free_surface) alpha = nu;
      if (b.kinds[j] == BoundaryKind::truncation_left || b.kinds[j] == BoundaryKind::truncation_right) alpha = I * k;
      M(i, j) = (i == j ? std::numbers::pi : 0.0) - f.dlog_r_dn + f.log_r * alpha;
    }
  }
  // Columns: the three radiation modes, scattering from the left and the
  // right, and the whole wave from the left made by its truncation boundary.
  Eigen::MatrixXcd beta = Eigen::MatrixXcd::Zero(n, mode_count + 3);
  for (int j = 0; j < n; ++j) {
    if (b.kinds[j] == BoundaryKind::truncation_left)
      beta(j, mode_count + 2) = -2.0 * I * k * from_left.potential(b.panels[j].midpoint());
    if (b.kinds[j] != BoundaryKind::body) continue;
    const auto N = generalised_normal(b.panels[j], section.roll_axis);
    for (int m = 0; m < mode_count; ++m) beta(j, m) = -N[m];
    const Vec2 q = b.panels[j].midpoint(), normal = -b.panels[j].outward_normal();
    beta(j, mode_count) = from_left.normal_derivative(q, normal);
    beta(j, mode_count + 1) = from_right.normal_derivative(q, normal);
  }
  const Eigen::MatrixXcd phi = M.partialPivLu().solve(-(S.cast<cd>() * beta));

  std::array<ModeVector, mode_count> phi_N{};  // integral phi_j N_i ds
  ModeVector scattered_left{}, scattered_right{}, incident_left{}, haskind{}, whole_wave{};
  for (int j = 0; j < n; ++j) {
    if (b.kinds[j] != BoundaryKind::body) continue;
    const auto N = generalised_normal(b.panels[j], section.roll_axis);
    const double l = b.panels[j].length();
    const Vec2 q = b.panels[j].midpoint(), normal = -b.panels[j].outward_normal();
    const cd phi_i = from_left.potential(q), dphi_i = from_left.normal_derivative(q, normal);
    for (int i = 0; i < mode_count; ++i) {
      for (int m = 0; m < mode_count; ++m) phi_N[m][i] += phi(j, m) * N[i] * l;
      scattered_left[i] += (phi_i + phi(j, mode_count)) * N[i] * l;
      scattered_right[i] += (from_right.potential(q) + phi(j, mode_count + 1)) * N[i] * l;
      whole_wave[i] += phi(j, mode_count + 2) * N[i] * l;
      incident_left[i] += phi_i * N[i] * l;
      haskind[i] += (phi_i * N[i] - phi(j, i) * dphi_i) * l;
    }
  }
  const cd pressure_factor = -I * omega * rho;
  for (int i = 0; i < mode_count; ++i) {
    for (int m = 0; m < mode_count; ++m) {
      r.radiation.added_mass(i, m) = -rho * phi_N[m][i].real();
      r.radiation.radiation_damping(i, m) = -rho * omega * phi_N[m][i].imag();
    }
    r.exciting_force[i] = pressure_factor * scattered_left[i];
    r.exciting_force_from_right[i] = pressure_factor * scattered_right[i];
    r.froude_krylov[i] = pressure_factor * incident_left[i];
    r.haskind_exciting_force[i] = pressure_factor * haskind[i];
  }

  // eta = (i omega / g) phi at z = 0; the amplitudes are referred to x = 0.
  const cd to_elevation = I * omega / g;
  auto far_field = [&](int column, BoundaryKind side, double x) {
    const ModeFit f = fit_propagating_mode(b, side, phi.col(column), from_left);
    r.evanescent_residual = std::max(r.evanescent_residual, f.residual);
    const double sign = side == BoundaryKind::truncation_right ? -1.0 : 1.0;
    return to_elevation * f.amplitude * std::exp(sign * I * k * x);
  };
  for (int m = 0; m < mode_count; ++m) {
    r.radiated_amplitude_left[m] = far_field(m, BoundaryKind::truncation_left, b.x_left);
    r.radiated_amplitude_right[m] = far_field(m, BoundaryKind::truncation_right, b.x_right);
  }
  // R and T from the whole-wave column: the scattered columns' analytic
  // incident wave meets the panels' slightly different discrete wave number
  // all along the free surface, and that residual radiates coherently into
  // the far field (not into the loads on the hull, which match Haskind's).
  // A wave made at the boundary travels with the discrete wave number from
  // the start, so only its phase at the hull, not its energy, is off.
  auto whole = phi.col(mode_count + 2).eval();
  for (int j = 0; j < n; ++j)
    if (b.kinds[j] == BoundaryKind::truncation_left) whole(j) -= from_left.potential(b.panels[j].midpoint());
  // That wave reaches the hull shifted in phase from the analytic incident
  // wave (the shift from the loads it makes there against the scattering
  // columns'); taking it out, R and T answer the same incident wave as the
  // exciting force and so the motion do, and from the hull out they travel
  // on the panels' wave like the radiated amplitudes, so the diffracted and
  // radiated waves add with the right relative phase (without this a free
  // body's |R|^2 + |T|^2 missed 1 by up to 4 %). The phase only: the two
  // loads' moduli differ by ~1e-3, the discretisation error, not a shift.
  cd whole_on_scattered = 0;
  for (int i = 0; i < mode_count; ++i) whole_on_scattered += pressure_factor * whole_wave[i] * std::conj(r.exciting_force[i]);
  const cd arrival = whole_on_scattered / std::abs(whole_on_scattered);
  const cd to_x0_left = std::exp(I * k * b.x_left) / arrival, to_x0_right = std::exp(-I * k * b.x_right) / arrival;
  r.reflection = to_elevation * fit_propagating_mode(b, BoundaryKind::truncation_left, whole, from_left).amplitude * to_x0_left;
  r.transmission = to_elevation *
                   fit_propagating_mode(b, BoundaryKind::truncation_right, phi.col(mode_count + 2), from_left).amplitude *
                   to_x0_right;
  return r;
}

}  // namespace wecopt::potential_flow
