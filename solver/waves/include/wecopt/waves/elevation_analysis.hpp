#pragma once
// Everything `wecopt analyze` reports for one free-surface gauge, as JSON.
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/waves/amplitude_spectrum.hpp"
#include "wecopt/waves/physical_constants.hpp"

namespace wecopt::waves {

struct AnalysisOptions {
  double spin_up_end = 0;   // s: samples before this time are discarded
  Window window = Window::hann;
  int harmonic_count = 3;   // f, 2f, 3f
  double min_frequency = 0; // Hz: the dominant tone is sought above this
  // Welch segment length, s; 0 picks a quarter of the analysed record
  // (7 half-overlapping segments).
  double welch_segment_duration = 0;
  // Spectrum arrays are written up to this frequency; 0 writes to Nyquist.
  double max_output_frequency = 0;
  // Still-water depth, m; when > 0 the wavelength and the wave power (6.9)
  // of the dominant wave are added.
  double depth = 0;
  double rho = water_density;
  double g = standard_gravity;
  // Expected elevation eta(t); when set, the RMSE (6.20) against it is added.
  std::function<double(double)> theoretical_elevation;
};

// t in s, eta in m (uniformly sampled; small jitter is resampled away).
nlohmann::json analyze_elevation(const std::vector<double>& t, const std::vector<double>& eta,
                                 const AnalysisOptions& options = {});

}  // namespace wecopt::waves
