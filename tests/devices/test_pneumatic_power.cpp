// The pneumatic model (5.3)-(5.7) on inputs small enough to work by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "wecopt/devices/pneumatic_power.hpp"
#include "wecopt/waves/dispersion.hpp"
#include "wecopt/waves/wave_energy.hpp"

using namespace wecopt::devices;

namespace {
// v(t) = V sin(2 pi t / T) sampled n times per period for `periods` periods.
void sine_record(double V, double T, int periods, int n, std::vector<double>& t, std::vector<double>& v) {
  for (int i = 0; i <= periods * n; ++i) {
    t.push_back(i * T / n);
    v.push_back(V * std::sin(2 * std::numbers::pi * i / n));
  }
}
}  // namespace

TEST(PneumaticModel, PressureIsSignedSquareOfDampedFlux) {
  // w = 2 m, B* = 1, rho_air = 1.225: k_dm = sqrt(1.225) / 2 (5.5);
  // v = 0.5 m/s gives q = 1 m^2/s (5.3) and p = k_dm^2 = 1.225 / 4 Pa (5.4).
  const PneumaticModel m{2.0, 1.0, 1.225};
  EXPECT_NEAR(m.damping_term(), std::sqrt(1.225) / 2, 1e-15);
  EXPECT_DOUBLE_EQ(m.air_flux(0.5), 1.0);
  EXPECT_NEAR(m.pressure(1.0), 0.30625, 1e-14);
  EXPECT_NEAR(m.pressure(-1.0), -0.30625, 1e-14);
  EXPECT_EQ(m.pressure(0.0), 0.0);
  // p q = B*^2 rho_air w |v|^3 = 1.225 * 2 * 0.125 W/m, either direction.
  EXPECT_NEAR(m.power(0.5), 0.30625, 1e-14);
  EXPECT_NEAR(m.power(-0.5), 0.30625, 1e-14);
  // B* = 2 quadruples the pressure.
  EXPECT_NEAR((PneumaticModel{2.0, 2.0, 1.225}.pressure(1.0)), 4 * 0.30625, 1e-13);
}

TEST(PneumaticModel, MeanPowerOfASineIsTheCubeMean) {
  // mean |sin|^3 over a period is 4 / (3 pi): P_owc = rho_air w B*^2 V^3 4/(3 pi)
  // = 1.225 * 3.3 * 4 / (3 pi) = 1.7156903 W/m for V = 1 m/s (5.2). The
  // trapezoidal rule on 2000 samples a period is within 1e-5 of it.
  std::vector<double> t, v;
  sine_record(1.0, 8.0, 5, 2000, t, v);
  const PneumaticModel m{3.3, 1.0, 1.225};
  EXPECT_NEAR(mean_pneumatic_power(m, t, v, {}), 1.715690286530632, 1e-5);
}

TEST(EnergyEfficiencyIndex, IsHundredTimesPowerOverIncidentPower) {
  // (5.7) with P_i = 1000 W/m: 100 * 1.7156903 / 1000 = 0.17156903; the same as
  // (5.1) 100 P_owc / (P_i b) with b = 1.
  std::vector<double> t, v;
  sine_record(1.0, 8.0, 5, 2000, t, v);
  const PneumaticModel m{3.3, 1.0, 1.225};
  const double eei = energy_efficiency_index(m, t, v, {}, 1000.0);
  EXPECT_NEAR(eei, 0.1715690286530632, 1e-6);
  EXPECT_NEAR(eei, 100 * mean_pneumatic_power(m, t, v, {}) / 1000.0, 1e-12);
}

TEST(EnergyEfficiencyIndex, AnalysisWindowSetsTs) {
  // Still water for 40 s, then 5 periods of V = 1 m/s: over the whole run
  // T_s = 80 s halves the index; the window [40, 80] s recovers 0.17156903.
  std::vector<double> t, v;
  sine_record(1.0, 8.0, 5, 2000, t, v);
  std::vector<double> t2, v2;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) t2.push_back(t[i]), v2.push_back(0.0);
  for (std::size_t i = 0; i < t.size(); ++i) t2.push_back(t[i] + 40.0), v2.push_back(v[i]);
  const PneumaticModel m{3.3, 1.0, 1.225};
  EXPECT_NEAR(energy_efficiency_index(m, t2, v2, {}, 1000.0), 0.1715690286530632 / 2, 1e-6);
  EXPECT_NEAR(energy_efficiency_index(m, t2, v2, {40.0, 80.0}, 1000.0), 0.1715690286530632, 1e-6);
}

TEST(EnergyEfficiencyIndex, SamplesWithoutASurfaceAreSkipped) {
  // A NaN sample (no free-surface particle in the chamber) must not poison
  // the integral: the intervals next to it are left out of the sum and of T_s.
  std::vector<double> t{0, 1, 2, 3, 4}, v{1, 1, std::nan(""), 1, 1};
  const PneumaticModel m{1.0, 1.0, 1.0};
  // Covered: [0,1] and [3,4], |v|^3 = 1: EEI = 100 * 1 * 1 * 2 / (2 * 10).
  EXPECT_NEAR(energy_efficiency_index(m, t, v, {}, 10.0), 10.0, 1e-12);
}

TEST(IncidentPower, ThesisBaseWave) {
  // (5.6) for H = 2.5 m, T = 8 s, d = 10 m: k = 0.0886224 rad/m from the
  // dispersion relation, P_i = 55808 W/m (evaluated independently in
  // Python to 1e-9; the project's docs/validation.md uses this value).
  const auto wave = wecopt::waves::RegularWave::from_period(2.5, 8.0, 10.0);
  EXPECT_NEAR(wave.wave_number, 0.08862244462, 1e-9);
  EXPECT_NEAR(wecopt::waves::stokes_incident_power(wave), 55808.437, 0.01);
}
