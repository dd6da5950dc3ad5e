#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "wecopt/waves/airy_wave.hpp"
#include "wecopt/waves/stokes_second_order.hpp"
#include "wecopt/waves/wave_energy.hpp"

using namespace wecopt::waves;

namespace {
constexpr double pi = std::numbers::pi;

// Section 6.2.1: T = 1.5 s, H = 0.16 m, d = 1.1 m.
RegularWave section_621_wave() { return RegularWave::from_period(0.16, 1.5, 1.1); }

// div u and curl u by central differences; both vanish for potential flow.
template <class Wave>
void expect_potential_flow(const Wave& w, double x, double z, double t) {
  const double h = 1e-5;
  const Eigen::Vector2d dx = (w.velocity(x + h, z, t) - w.velocity(x - h, z, t)) / (2 * h);
  const Eigen::Vector2d dz = (w.velocity(x, z + h, t) - w.velocity(x, z - h, t)) / (2 * h);
  // Difference error ~ h^2 k^3 u ~ 1e-9; tolerance 1e-7 1/s.
  EXPECT_NEAR(dx.x() + dz.y(), 0.0, 1e-7) << "divergence at z = " << z;
  EXPECT_NEAR(dz.x() - dx.y(), 0.0, 1e-7) << "vorticity at z = " << z;
}
}  // namespace

TEST(AiryWave, ElevationAndKinematicSurfaceCondition) {
  const auto wave = section_621_wave();
  const AiryWave airy(wave);
  EXPECT_DOUBLE_EQ(airy.elevation(0, 0), 0.08);
  // Linear kinematic condition w(z = 0) = d eta / dt, tolerance 1e-8 m/s.
  const double h = 1e-6, x = 3.4, t = 2.2;
  const double deta_dt = (airy.elevation(x, t + h) - airy.elevation(x, t - h)) / (2 * h);
  EXPECT_NEAR(airy.velocity(x, 0, t).y(), deta_dt, 1e-8);
  // Horizontal velocity under a crest (H/2) w cosh(k(d+z))/sinh(kd).
  const double z = -0.2;
  EXPECT_NEAR(airy.velocity(0, z, 0).x(),
              0.08 * wave.omega * std::cosh(wave.wave_number * (1.1 + z)) / std::sinh(wave.kd()), 1e-14);
  for (double zz : {-1.0, -0.5, -0.2, 0.0}) expect_potential_flow(airy, x, zz, t);
}

TEST(StokesSecondOrder, FirstOrderPartIsAiryAndSecondIsBound) {
  const auto wave = section_621_wave();
  const StokesSecondOrder stokes(wave);
  const AiryWave airy(wave);
  const double a2 = stokes.second_harmonic_amplitude();
  // Crest a + a2, trough -a + a2: the height stays H.
  EXPECT_NEAR(stokes.elevation(0, 0), 0.08 + a2, 1e-15);
  EXPECT_NEAR(stokes.elevation(wave.wavelength() / 2, 0), -0.08 + a2, 1e-15);
  // At a node of the first harmonic only the second is left.
  EXPECT_NEAR(stokes.elevation(wave.wavelength() / 4, 0), -a2, 1e-15);
  EXPECT_NEAR(airy.elevation(wave.wavelength() / 4, 0), 0.0, 1e-15);
  for (double z : {-1.0, -0.5, -0.2, 0.0}) expect_potential_flow(stokes, 3.4, z, 0.7);
  // (6.18)'s first term, (H/2)(gk/w) cosh(k(d+z))/cosh(kd), is Airy's
  // (H/2) w cosh(k(d+z))/sinh(kd) through the dispersion relation; the
  // second is O(kH) smaller, so for H = 1e-7 m they agree to 1e-5.
  const auto tiny = RegularWave::from_period(1e-7, 1.5, 1.1);
  const Eigen::Vector2d v_stokes = StokesSecondOrder(tiny).velocity(3.4, -0.2, 0.3);
  const Eigen::Vector2d v_airy = AiryWave(tiny).velocity(3.4, -0.2, 0.3);
  EXPECT_NEAR((v_stokes - v_airy).norm() / v_airy.norm(), 0.0, 1e-5);
}

TEST(StokesSecondOrder, DeepWaterSecondHarmonicIsKaSquaredOverTwo) {
  // kd -> infinity: H^2 k/16 cosh(kd)(2 + cosh 2kd)/sinh^3(kd) -> k a^2 / 2
  // (Dean & Dalrymple 1991, 11.3); at kd = 15 the difference is ~1e-13.
  const auto wave = RegularWave::from_wavelength(0.1, 1.0, 15.0 / (2 * pi));
  const StokesSecondOrder stokes(wave);
  EXPECT_NEAR(stokes.second_harmonic_amplitude() / (wave.wave_number * 0.05 * 0.05 / 2), 1.0, 1e-9);
}

TEST(WaveEnergy, ReproducesTable31EnergyDensities) {
  // E_T of Table 3.1 (../shared/reference/thesis-tables.md) is
  // rho g H^2 / 8 with rho = 1000 kg/m^3 and g = 9.81 m/s^2; the table's
  // last digit is rounded, tolerance 0.03 %.
  EXPECT_NEAR(energy_density(0.0250), 0.7664, 3e-4 * 0.7664);
  EXPECT_NEAR(energy_density(0.0500), 3.0654, 3e-4 * 3.0654);
  EXPECT_NEAR(energy_density(0.0800), 7.8480, 3e-4 * 7.8480);
  EXPECT_NEAR(energy_density(0.1000), 12.260, 3e-4 * 12.260);
}

TEST(WaveEnergy, PowerIsEnergyTimesGroupVelocity) {
  const auto wave = section_621_wave();
  // (6.9) = E c_g, tolerance 1e-12 relative.
  EXPECT_NEAR(wave_power_per_metre(wave) / (energy_density(0.16) * group_velocity(wave.wave_number, 1.1)),
              1.0, 1e-12);
  // Deep water: c_g = g T / (4 pi), so J = rho g^2 H^2 T / (32 pi).
  const auto deep = RegularWave::from_period(1.0, 8.0, 1000.0);
  EXPECT_NEAR(wave_power_per_metre(deep) / (1000 * 9.81 * 9.81 * 8.0 / (32 * pi)), 1.0, 1e-12);
}

TEST(WaveEnergy, StokesIncidentPowerOf56) {
  // (5.6) is (6.9) times (1 + 9/64 H^2 / (k^4 d^6)); it tends to (6.9) as
  // H -> 0 relative to the depth. Chapter 5's wave, H = 2.5 m, T = 8 s,
  // d = 10 m.
  const auto owc = RegularWave::from_period(2.5, 8.0, 10.0);
  const double k = owc.wave_number;
  EXPECT_NEAR(stokes_incident_power(owc) / wave_power_per_metre(owc),
              1 + 9.0 / 64 * 2.5 * 2.5 / (std::pow(k, 4) * 1e6), 1e-14);
  const auto tiny = RegularWave::from_period(1e-4, 8.0, 10.0);
  EXPECT_NEAR(stokes_incident_power(tiny) / wave_power_per_metre(tiny), 1.0, 1e-6);
}
