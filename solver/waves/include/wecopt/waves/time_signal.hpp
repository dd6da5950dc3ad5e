#pragma once
// Scalar functions of time given with their first two derivatives, so that
// paddle velocities and accelerations are exact, not finite differences.
#include <vector>

namespace wecopt::waves {

struct TimeDerivatives {
  double value = 0;
  double rate = 0;          // d/dt
  double acceleration = 0;  // d^2/dt^2
};

// Product rule up to the second derivative.
TimeDerivatives operator*(const TimeDerivatives& a, const TimeDerivatives& b);

// Start-up ramp R(t) = tanh(rate t) of (2.16), 0 before t = 0.
class TanhRamp {
 public:
  explicit TanhRamp(double rate);
  TimeDerivatives at(double t) const;
  double rate() const { return rate_; }

 private:
  double rate_;
};

// sum_i a_i sin(w_i t + e_i): the form of (2.21) and (2.22).
struct Harmonic {
  double amplitude = 0;
  double omega = 0;
  double phase = 0;
};

class HarmonicSeries {
 public:
  explicit HarmonicSeries(std::vector<Harmonic> harmonics);
  TimeDerivatives at(double t) const;
  const std::vector<Harmonic>& harmonics() const { return harmonics_; }

 private:
  std::vector<Harmonic> harmonics_;
};

}  // namespace wecopt::waves
