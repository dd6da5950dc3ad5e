#include "wecopt/waves/jonswap.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "wecopt/waves/validation.hpp"

namespace wecopt::waves {

JonswapSpectrum::JonswapSpectrum(JonswapParameters parameters) : p_(parameters) {
  require_positive("peak frequency fp", p_.peak_frequency);
  require_positive("alpha", p_.alpha);
  require_in_range("gamma", p_.gamma, 1.0, 20.0);
  require_positive("tau below fp", p_.tau_below);
  require_positive("tau above fp", p_.tau_above);
  require_positive("g", p_.g);
}

double JonswapSpectrum::density(double f) const {
  if (f <= 0) return 0;
  const double fp = p_.peak_frequency;
  const double tau = f <= fp ? p_.tau_below : p_.tau_above;
  const double r = (f - fp) / (tau * fp);
  const double peak_enhancement = std::pow(p_.gamma, std::exp(-r * r / 2));
  const double two_pi4 = std::pow(2 * std::numbers::pi, 4);
  return p_.alpha * p_.g * p_.g / two_pi4 * std::pow(f, -5) *
         std::exp(-1.25 * std::pow(f / fp, -4)) * peak_enhancement;  // (3.1)
}

JonswapSpectrum JonswapSpectrum::scaled_to_hm0(double hm0, FrequencyBand band) const {
  require_positive("target Hm0", hm0);
  const double m0 = spectral_moment(*this, 0, band);
  if (!(m0 > 0)) {
    throw std::invalid_argument("frequency band has no JONSWAP energy: band must overlap "
                                "the spectrum around fp");
  }
  JonswapParameters scaled = p_;
  scaled.alpha *= (hm0 / 4) * (hm0 / 4) / m0;
  return JonswapSpectrum(scaled);
}

double spectral_moment(const std::function<double(double)>& density, int order,
                       FrequencyBand band, int intervals) {
  require_non_negative("band low frequency", band.low);
  require_positive("band width (high - low frequency)", band.width());
  require_in_range("integration intervals", intervals, 2, 1e8);
  if (intervals % 2) ++intervals;
  const double h = band.width() / intervals;
  auto integrand = [&](double f) { return std::pow(f, order) * density(f); };
  double sum = integrand(band.low) + integrand(band.high);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 ? 4 : 2) * integrand(band.low + i * h);
  return sum * h / 3;
}

}  // namespace wecopt::waves
