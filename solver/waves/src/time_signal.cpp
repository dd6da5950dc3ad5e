#include "wecopt/waves/time_signal.hpp"

#include <cmath>

#include "wecopt/waves/validation.hpp"

namespace wecopt::waves {

TimeDerivatives operator*(const TimeDerivatives& a, const TimeDerivatives& b) {
  return {a.value * b.value, a.rate * b.value + a.value * b.rate,
          a.acceleration * b.value + 2 * a.rate * b.rate + a.value * b.acceleration};
}

TanhRamp::TanhRamp(double rate) : rate_(rate) { require_positive("ramp rate", rate); }

TimeDerivatives TanhRamp::at(double t) const {
  if (t <= 0) return {};
  const double r = std::tanh(rate_ * t);
  const double sech2 = 1 - r * r;
  return {r, rate_ * sech2, -2 * rate_ * rate_ * sech2 * r};
}

HarmonicSeries::HarmonicSeries(std::vector<Harmonic> harmonics)
    : harmonics_(std::move(harmonics)) {
  for (const auto& h : harmonics_) {
    require_non_negative("harmonic amplitude", h.amplitude);
    require_positive("harmonic omega", h.omega);
  }
}

TimeDerivatives HarmonicSeries::at(double t) const {
  TimeDerivatives s;
  for (const auto& h : harmonics_) {
    const double phase = h.omega * t + h.phase;
    const double sn = std::sin(phase), cs = std::cos(phase);
    s.value += h.amplitude * sn;
    s.rate += h.amplitude * h.omega * cs;
    s.acceleration -= h.amplitude * h.omega * h.omega * sn;
  }
  return s;
}

}  // namespace wecopt::waves
