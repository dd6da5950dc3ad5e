#include "wecopt/waves/elevation_analysis.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "wecopt/waves/phase_alignment.hpp"
#include "wecopt/waves/rmse.hpp"
#include "wecopt/waves/stokes_second_order.hpp"

using namespace wecopt::waves;

namespace {

// Section 6.2.1 gauge: Stokes second order, T = 1.5 s, H = 0.16 m,
// d = 1.1 m, at x = 3.4 m, sampled at 50 Hz for 40 s, preceded by a 5 s
// "spin-up" of garbage that the analysis must drop.
struct Gauge {
  std::vector<double> t, eta;
};

Gauge section_621_gauge(const StokesSecondOrder& stokes) {
  Gauge g;
  for (int i = 0; i < 2250; ++i) {
    const double t = i * 0.02;
    g.t.push_back(t);
    g.eta.push_back(t < 5.0 ? 0.3 * std::sin(37.0 * t) : stokes.elevation(3.4, t));
  }
  return g;
}

}  // namespace

TEST(AnalyzeElevation, StokesSecondOrderGauge) {
  const auto wave = RegularWave::from_period(0.16, 1.5, 1.1);
  const StokesSecondOrder stokes(wave);
  const auto g = section_621_gauge(stokes);
  AnalysisOptions options;
  options.spin_up_end = 5.0;
  options.depth = 1.1;
  options.max_output_frequency = 5.0;
  options.theoretical_elevation = [&](double t) { return stokes.elevation(3.4, t); };
  const auto out = analyze_elevation(g.t, g.eta, options);

  EXPECT_NEAR(out["record"]["start_time_s"].get<double>(), 5.0, 1e-12);
  EXPECT_EQ(out["record"]["samples"].get<int>(), 2000);
  // Exact answers from (6.17); tolerances: frequency 1e-6 relative (tone
  // refinement), amplitudes 1e-3 relative, zero-crossing height 0.2 %
  // (crest + a2 minus trough + a2 = H exactly; parabolic extremes at 33
  // samples a period).
  EXPECT_NEAR(out["dominant_frequency_hz"].get<double>() * 1.5, 1.0, 1e-6);
  EXPECT_NEAR(out["harmonics"][0]["amplitude_m"].get<double>() / 0.08, 1.0, 1e-3);
  EXPECT_NEAR(out["harmonics"][1]["amplitude_m"].get<double>() / stokes.second_harmonic_amplitude(), 1.0, 1e-3);
  EXPECT_NEAR(out["zero_upcrossing"]["mean_height_m"].get<double>() / 0.16, 1.0, 2e-3);
  EXPECT_NEAR(out["zero_upcrossing"]["mean_period_s"].get<double>() / 1.5, 1.0, 1e-3);
  // m0 = (a^2 + a2^2) / 2; Hm0 and rho g m0 within 2 % (Welch over 10 s
  // segments spreads but keeps the variance).
  const double a2 = stokes.second_harmonic_amplitude();
  const double m0 = (0.08 * 0.08 + a2 * a2) / 2;
  EXPECT_NEAR(out["hm0_m"].get<double>() / (4 * std::sqrt(m0)), 1.0, 0.02);
  EXPECT_NEAR(out["energy_density_j_per_m2"].get<double>() / (1000 * 9.81 * m0), 1.0, 0.04);
  EXPECT_NEAR(out["peak_frequency_hz"].get<double>() * 1.5, 1.0, 0.02);
  EXPECT_NEAR(out["wavelength_m"].get<double>(), wave.wavelength(), 1e-3 * wave.wavelength());
  EXPECT_LT(out["rmse_m"].get<double>(), 1e-12);
  // Arrays: matching lengths, cut at 5 Hz.
  const auto& spectrum = out["amplitude_spectrum"];
  EXPECT_EQ(spectrum["frequency_hz"].size(), spectrum["amplitude_m"].size());
  EXPECT_LE(spectrum["frequency_hz"].back().get<double>(), 5.0);
  EXPECT_EQ(spectrum["window"], "hann");
  EXPECT_EQ(out["spectral_density"]["frequency_hz"].size(), out["spectral_density"]["density_m2_per_hz"].size());
}

TEST(AnalyzeElevation, RefusesBadOptionsNamingTheField) {
  const std::vector<double> t{0, 1, 2, 3, 4, 5}, eta{0, 1, 0, -1, 0, 1};
  AnalysisOptions options;
  options.harmonic_count = 0;
  try {
    analyze_elevation(t, eta, options);
    FAIL() << "harmonic_count = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("harmonic_count"), std::string::npos);
  }
  options.harmonic_count = 3;
  options.spin_up_end = 10;
  EXPECT_THROW(analyze_elevation(t, eta, options), std::invalid_argument);
}

TEST(PhaseAlignment, RecoversThePhaseOfAShiftedStokesRecord) {
  // A record of the section 6.2.1 wave with phase 0.7 rad at x = 3.4 m:
  // the matching phase is 0.7 within 1e-4 rad (Hann leakage of the second
  // harmonic), and the aligned theory then has an RMSE below 1e-5 m.
  const auto wave = RegularWave::from_period(0.16, 1.5, 1.1);
  const StokesSecondOrder shifted(wave, 0.7);
  UniformRecord r;
  r.start_time = 12.0;
  r.sample_interval = 0.02;
  for (int i = 0; i < 1500; ++i) r.values.push_back(shifted.elevation(3.4, r.time(i)));
  const double phase = matching_wave_phase(r, wave, 3.4);
  EXPECT_NEAR(phase, 0.7, 1e-4);
  const StokesSecondOrder aligned(wave, phase);
  EXPECT_LT(rmse(r, [&](double t) { return aligned.elevation(3.4, t); }), 1e-5);
}
