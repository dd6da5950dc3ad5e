#include "wecopt/waves/reflection.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "wecopt/waves/dispersion.hpp"
#include "wecopt/waves/fft.hpp"
#include "wecopt/waves/validation.hpp"

namespace wecopt::waves {

namespace {

constexpr double min_spacing_ratio = 0.05, max_spacing_ratio = 0.45;  // Goda & Suzuki

void require_same_sampling(const UniformRecord& a, const UniformRecord& b) {
  if (a.values.size() != b.values.size() ||
      std::abs(a.sample_interval - b.sample_interval) > 1e-9 * a.sample_interval ||
      std::abs(a.start_time - b.start_time) > 1e-6 * a.sample_interval) {
    throw std::invalid_argument("reflection analysis: the two gauge records must have the same "
                                "start time, sample interval and sample count");
  }
}

}  // namespace

IncidentReflected separate_incident_reflected(std::complex<double> z1, std::complex<double> z2,
                                              double k, double spacing) {
  const double s = std::sin(k * spacing);
  if (std::abs(s) < 1e-6) {
    throw std::invalid_argument("gauge spacing = " + std::to_string(spacing) +
                                " m is a multiple of half a wavelength: spacing / wavelength "
                                "must be in (0.05, 0.45) modulo 1/2");
  }
  const std::complex<double> e = std::polar(1.0, k * spacing);
  const std::complex<double> denominator(0, 2 * s);
  return {(z1 * e - z2) / denominator, (z2 - z1 * std::conj(e)) / denominator};
}

ReflectionAnalysis goda_suzuki_reflection_regular(const UniformRecord& gauge1,
                                                  const UniformRecord& gauge2, double spacing,
                                                  double depth, double frequency, double g) {
  require_same_sampling(gauge1, gauge2);
  require_positive("gauge spacing", spacing);
  if (frequency <= 0) frequency = dominant_tone(gauge1).frequency;
  const double k = wave_number(2 * std::numbers::pi * frequency, depth, g);
  const double ratio = spacing * k / (2 * std::numbers::pi);
  const double folded = ratio - std::floor(2 * ratio) / 2;
  if (folded < min_spacing_ratio || folded > max_spacing_ratio) {
    throw std::invalid_argument("gauge spacing / wavelength = " + std::to_string(ratio) +
                                ": must be in (0.05, 0.45) modulo 1/2 for the two-gauge method");
  }
  const auto parts = separate_incident_reflected(complex_amplitude_at(gauge1, frequency),
                                                 complex_amplitude_at(gauge2, frequency), k, spacing);
  ReflectionAnalysis r;
  r.incident_height = 2 * std::abs(parts.incident);
  r.reflected_height = 2 * std::abs(parts.reflected);
  r.reflection_coefficient = r.reflected_height / r.incident_height;
  r.band = {frequency, frequency};
  r.frequencies_used = 1;
  return r;
}

ReflectionAnalysis goda_suzuki_reflection(const UniformRecord& gauge1, const UniformRecord& gauge2,
                                          double spacing, double depth, FrequencyBand band,
                                          double g) {
  require_same_sampling(gauge1, gauge2);
  require_positive("gauge spacing", spacing);
  require_positive("band low frequency", band.low);
  require_positive("band width (high - low frequency)", band.width());
  const std::size_t n = gauge1.values.size();
  const auto w = window_coefficients(Window::hann, n);
  auto transform = [&](const UniformRecord& r) {
    const double mean = r.mean();
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) y[i] = (r.values[i] - mean) * w[i];
    return fft(y);
  };
  const auto X1 = transform(gauge1), X2 = transform(gauge2);
  double w2 = 0;
  for (double v : w) w2 += v * v;
  // One-sided variance per bin, as in welch_spectral_density: 2 |X|^2 / (N sum w^2).
  const double to_variance = 2.0 / (n * w2);
  const double df = 1 / (n * gauge1.sample_interval);

  ReflectionAnalysis r;
  double incident_m0 = 0, reflected_m0 = 0;
  r.band = {band.high, band.low};
  for (std::size_t k = 1; 2 * k < n; ++k) {
    const double f = k * df;
    if (!band.contains(f)) continue;
    const double wave_k = wave_number(2 * std::numbers::pi * f, depth, g);
    const double ratio = spacing * wave_k / (2 * std::numbers::pi);
    const double folded = ratio - std::floor(2 * ratio) / 2;
    if (folded < min_spacing_ratio || folded > max_spacing_ratio) continue;
    // The FFT phase is referred to the record's first sample at both gauges
    // alike, which is all the separation needs.
    const auto parts = separate_incident_reflected(X1[k], X2[k], wave_k, spacing);
    incident_m0 += std::norm(parts.incident) * to_variance;
    reflected_m0 += std::norm(parts.reflected) * to_variance;
    r.band.low = std::min(r.band.low, f);
    r.band.high = std::max(r.band.high, f);
    ++r.frequencies_used;
  }
  if (r.frequencies_used == 0 || !(incident_m0 > 0)) {
    throw std::invalid_argument("no frequency in the band has 0.05 < gauge spacing / wavelength "
                                "< 0.45 and incident energy: change the gauge spacing or band");
  }
  r.incident_height = 4 * std::sqrt(incident_m0);
  r.reflected_height = 4 * std::sqrt(reflected_m0);
  r.reflection_coefficient = std::sqrt(reflected_m0 / incident_m0);
  return r;
}

}  // namespace wecopt::waves
