#pragma once
// One-sided amplitude spectrum of a record and the tones in it.
//
// Scaling: A_k = 2 |X_k| / sum(w_n) (A_0 and the Nyquist bin without the 2),
// X the DFT of the windowed record. Dividing by the window's sum corrects
// its coherent gain (1/2 for Hann), so a sine of amplitude a centred on a
// bin shows a peak of exactly a. Between bins the peak drops (to 0.85 a for
// Hann at half a bin): the tone functions below remove that by evaluating
// the windowed transform at the refined frequency itself.
#include <complex>
#include <vector>

#include "wecopt/waves/uniform_record.hpp"

namespace wecopt::waves {

enum class Window {
  rectangular,
  hann,  // periodic Hann, w_n = (1 - cos(2 pi n / N)) / 2; the default
};

std::vector<double> window_coefficients(Window window, std::size_t n);

struct AmplitudeSpectrum {
  std::vector<double> frequency;  // Hz, k / (N dt)
  std::vector<double> amplitude;  // m for an elevation record
  double resolution = 0;          // Hz, 1 / (N dt)
};

// The record's mean is removed first, so that bin 0 does not leak into the
// lowest wave frequencies.
AmplitudeSpectrum amplitude_spectrum(const UniformRecord& record, Window window = Window::hann);

// Windowed transform at any frequency f (not only a bin), scaled like
// amplitude_spectrum: for y = a cos(2 pi f t + p) about its mean it returns
// about a exp(i p), t the record's absolute time.
std::complex<double> complex_amplitude_at(const UniformRecord& record, double frequency,
                                          Window window = Window::hann);

struct Tone {
  double frequency = 0;  // Hz
  double amplitude = 0;
  double phase = 0;      // rad, of cos(2 pi f t + phase)
};

// The strongest tone at or above `min_frequency`: the largest bin, a
// parabola through the logarithms of it and its neighbours (a Gaussian fit,
// near exact for the Hann main lobe), then a golden-section search of the
// windowed transform's magnitude within half a bin of that estimate.
Tone dominant_tone(const UniformRecord& record, Window window = Window::hann,
                   double min_frequency = 0);

// The tones at n f0 for n = 1..count (bound harmonics sit exactly there).
std::vector<Tone> harmonics(const UniformRecord& record, double fundamental, int count,
                            Window window = Window::hann);

}  // namespace wecopt::waves
