#pragma once
// The JONSWAP spectrum (3.1) (Hasselmann et al. 1973) with the exponent
// exp[-1.25 (f/fp)^-4] (the minus sign the thesis lost; physics notes).
#include <functional>

#include "wecopt/waves/irregular_sea.hpp"
#include "wecopt/waves/physical_constants.hpp"

namespace wecopt::waves {

struct JonswapParameters {
  double peak_frequency = 0;  // fp, Hz
  double alpha = 0.0081;      // Phillips constant; the thesis keeps it fixed
  double gamma = 3.3;         // peak enhancement
  double tau_below = 0.07;    // peak width for f <= fp
  double tau_above = 0.09;    // peak width for f > fp
  double g = standard_gravity;
};

class JonswapSpectrum {
 public:
  explicit JonswapSpectrum(JonswapParameters parameters);

  // S(f) in m^2/Hz, (3.1).
  double density(double frequency) const;
  double operator()(double frequency) const { return density(frequency); }
  const JonswapParameters& parameters() const { return p_; }

  // The same shape with alpha rescaled so that the spectrum integrated over
  // `band` (the band the paddle generates) has m0 = (hm0 / 4)^2. The thesis
  // does not do this: it fixes alpha = 0.0081, which is the default.
  JonswapSpectrum scaled_to_hm0(double hm0, FrequencyBand band) const;

 private:
  JonswapParameters p_;
};

// m_n = integral of f^n S(f) df over `band`, composite Simpson's rule.
double spectral_moment(const std::function<double(double)>& density, int order,
                       FrequencyBand band, int intervals = 20000);

}  // namespace wecopt::waves
