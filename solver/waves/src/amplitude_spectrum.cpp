#include "wecopt/waves/amplitude_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "wecopt/waves/fft.hpp"
#include "wecopt/waves/validation.hpp"

namespace wecopt::waves {

std::vector<double> window_coefficients(Window window, std::size_t n) {
  std::vector<double> w(n, 1.0);
  if (window == Window::hann) {
    for (std::size_t i = 0; i < n; ++i) w[i] = 0.5 * (1 - std::cos(2 * std::numbers::pi * i / n));
  }
  return w;
}

namespace {

std::vector<double> windowed_anomaly(const UniformRecord& record, const std::vector<double>& w) {
  const double mean = record.mean();
  std::vector<double> y(record.values.size());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = (record.values[i] - mean) * w[i];
  return y;
}

double sum(const std::vector<double>& w) { return std::accumulate(w.begin(), w.end(), 0.0); }

}  // namespace

AmplitudeSpectrum amplitude_spectrum(const UniformRecord& record, Window window) {
  const std::size_t n = record.values.size();
  require_in_range("record sample count", n, 4, 1e9);
  const auto w = window_coefficients(window, n);
  const auto X = fft(windowed_anomaly(record, w));
  const double gain = sum(w);
  AmplitudeSpectrum s;
  s.resolution = 1 / (n * record.sample_interval);
  for (std::size_t k = 0; k <= n / 2; ++k) {
    const bool unpaired = k == 0 || 2 * k == n;
    s.frequency.push_back(k * s.resolution);
    s.amplitude.push_back((unpaired ? 1 : 2) * std::abs(X[k]) / gain);
  }
  return s;
}

std::complex<double> complex_amplitude_at(const UniformRecord& record, double frequency,
                                          Window window) {
  const std::size_t n = record.values.size();
  const auto w = window_coefficients(window, n);
  const auto y = windowed_anomaly(record, w);
  const double omega = 2 * std::numbers::pi * frequency;
  std::complex<double> z = 0;
  for (std::size_t i = 0; i < n; ++i) z += y[i] * std::polar(1.0, -omega * record.time(i));
  return 2.0 * z / sum(w);
}

Tone dominant_tone(const UniformRecord& record, Window window, double min_frequency) {
  const auto s = amplitude_spectrum(record, window);
  std::size_t best = 0;
  for (std::size_t k = 1; k + 1 < s.amplitude.size(); ++k) {
    if (s.frequency[k] < min_frequency) continue;
    if (best == 0 || s.amplitude[k] > s.amplitude[best]) best = k;
  }
  if (best == 0 || !(s.amplitude[best] > 0)) {
    throw std::invalid_argument("record has no oscillation above min_frequency = " +
                                std::to_string(min_frequency) + " Hz below its Nyquist frequency " +
                                std::to_string(s.frequency.back()) + " Hz");
  }
  const double a = std::log(std::max(s.amplitude[best - 1], 1e-300));
  const double b = std::log(s.amplitude[best]);
  const double c = std::log(std::max(s.amplitude[best + 1], 1e-300));
  const double curvature = a - 2 * b + c;
  const double offset = curvature < 0 ? std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5) : 0.0;
  double lo = s.frequency[best] + (offset - 0.5) * s.resolution;
  double hi = s.frequency[best] + (offset + 0.5) * s.resolution;
  auto magnitude = [&](double f) { return std::abs(complex_amplitude_at(record, f, window)); };
  const double inv_phi = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - inv_phi * (hi - lo), x2 = lo + inv_phi * (hi - lo);
  double m1 = magnitude(x1), m2 = magnitude(x2);
  while (hi - lo > 1e-10 * s.resolution) {
    if (m1 < m2) {
      lo = x1, x1 = x2, m1 = m2;
      x2 = lo + inv_phi * (hi - lo), m2 = magnitude(x2);
    } else {
      hi = x2, x2 = x1, m2 = m1;
      x1 = hi - inv_phi * (hi - lo), m1 = magnitude(x1);
    }
  }
  const double f = (lo + hi) / 2;
  const auto z = complex_amplitude_at(record, f, window);
  return {f, std::abs(z), std::arg(z)};
}

std::vector<Tone> harmonics(const UniformRecord& record, double fundamental, int count,
                            Window window) {
  require_positive("fundamental frequency", fundamental);
  std::vector<Tone> tones;
  const double nyquist = record.sample_rate() / 2;
  for (int n = 1; n <= count && n * fundamental < nyquist; ++n) {
    const auto z = complex_amplitude_at(record, n * fundamental, window);
    tones.push_back({n * fundamental, std::abs(z), std::arg(z)});
  }
  return tones;
}

}  // namespace wecopt::waves
