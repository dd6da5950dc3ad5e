#include "wecopt/waves/reflection.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "wecopt/waves/dispersion.hpp"
#include "wecopt/waves/jonswap.hpp"

using namespace wecopt::waves;

namespace {
constexpr double pi = std::numbers::pi;

UniformRecord gauge(double x, double duration, double dt, const std::function<double(double, double)>& eta) {
  UniformRecord r;
  r.sample_interval = dt;
  for (double t = 0; t < duration - dt / 2; t += dt) r.values.push_back(eta(x, t));
  return r;
}
}  // namespace

TEST(GodaSuzuki, RegularIncidentAndReflectedWaves) {
  // T = 1.2 s, d = 1 m, incident a = 0.05 m, reflected 0.3 a with its own
  // phase; gauges at 2.0 m and 2.4 m (spacing / L = 0.19). Expected Kr = 0.3,
  // H_I = 0.1 m; tolerance 1e-3 (Hann leakage of the -f image over 40 s).
  const auto wave = RegularWave::from_period(0.1, 1.2, 1.0);
  const double k = wave.wave_number, w = wave.omega;
  auto eta = [&](double x, double t) {
    return 0.05 * std::cos(k * x - w * t + 0.2) + 0.015 * std::cos(-k * x - w * t + 1.9);
  };
  const auto g1 = gauge(2.0, 40.3, 0.01, eta), g2 = gauge(2.4, 40.3, 0.01, eta);
  const auto r = goda_suzuki_reflection_regular(g1, g2, 0.4, 1.0);
  EXPECT_NEAR(r.reflection_coefficient, 0.3, 1e-3);
  EXPECT_NEAR(r.incident_height, 0.1, 1e-4);
  EXPECT_NEAR(r.reflected_height, 0.03, 1e-4);
  EXPECT_NEAR(r.band.low, 1 / 1.2, 1e-6);
  // Half a wavelength apart the two gauges see the same thing: refused.
  EXPECT_THROW(goda_suzuki_reflection_regular(g1, g2, wave.wavelength() / 2, 1.0, 1 / 1.2),
               std::invalid_argument);
}

TEST(GodaSuzuki, IrregularIncidentAndReflectedSeas) {
  // JONSWAP incident sea (fp = 0.6 Hz, d = 1 m) and a reflected one with
  // every amplitude times 0.25 and independent phases; gauges 0.3 m apart.
  // Expected Kr = 0.25 and incident Hm0 = 4 sqrt(m0) over the band;
  // tolerance 5 % (bins whose spacing/L falls outside 0.05-0.45 are left
  // out, and leakage mixes neighbouring bins).
  const JonswapSpectrum spectrum({.peak_frequency = 0.6});
  const FrequencyBand band{0.35, 2.0};
  const auto incident = discretise_spectrum(spectrum, band, 150, 1.0, 5);
  auto reflected = discretise_spectrum(spectrum, band, 150, 1.0, 6);
  for (auto& c : reflected.components) c.amplitude *= 0.25;
  auto eta = [&](double x, double t) { return incident.elevation(x, t) + reflected.elevation(-x, t); };
  const auto g1 = gauge(2.0, 600.0, 0.05, eta), g2 = gauge(2.3, 600.0, 0.05, eta);
  const auto r = goda_suzuki_reflection(g1, g2, 0.3, 1.0, band);
  EXPECT_NEAR(r.reflection_coefficient / 0.25, 1.0, 0.05);
  EXPECT_NEAR(r.incident_height / (4 * std::sqrt(incident.variance())), 1.0, 0.05);
  EXPECT_GT(r.frequencies_used, 100);
}

TEST(GodaSuzuki, SeparationOfKnownComplexAmplitudes) {
  // Z1 = aI + aR, Z2 = aI e^{-ik dl} + aR e^{ik dl} solved back exactly.
  const std::complex<double> aI(0.3, -0.1), aR(0.05, 0.02);
  const double k = 2.1, dl = 0.37;
  const auto z2 = aI * std::polar(1.0, -k * dl) + aR * std::polar(1.0, k * dl);
  const auto parts = separate_incident_reflected(aI + aR, z2, k, dl);
  EXPECT_NEAR(std::abs(parts.incident - aI), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(parts.reflected - aR), 0.0, 1e-15);
}
