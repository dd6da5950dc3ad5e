#include "wecopt/waves/dispersion.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "wecopt/waves/validation.hpp"

namespace wecopt::waves {

namespace {

// Explicit approximation of Fenton & McKee (1990, Coastal Eng. 14, 499),
// within 1.7 % of the root everywhere: a start from which Newton converges
// in a few steps. alpha = w^2 d / g; returns kd.
double fenton_mckee_kd(double alpha) {
  return alpha * std::pow(1.0 / std::tanh(std::pow(alpha, 0.75)), 2.0 / 3.0);
}

}  // namespace

double deep_water_wave_number(double omega, double g) {
  require_positive("omega", omega);
  require_positive("g", g);
  return omega * omega / g;
}

double wave_number(double omega, double depth, double g) {
  require_positive("omega", omega);
  require_positive("depth", depth);
  require_positive("g", g);
  if (std::isinf(depth)) return deep_water_wave_number(omega, g);
  const double alpha = omega * omega * depth / g;
  // Newton on f(y) = y tanh y - alpha, y = kd.
  double y = fenton_mckee_kd(alpha);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double t = std::tanh(y);
    const double c = std::cosh(y);
    const double f = y * t - alpha;
    const double df = t + y / (c * c);
    const double step = f / df;
    y -= step;
    if (std::abs(step) <= 4e-16 * y) break;
  }
  return y / depth;
}

double angular_frequency(double wave_number, double depth, double g) {
  require_positive("wave_number", wave_number);
  require_positive("depth", depth);
  require_positive("g", g);
  const double t = std::isinf(depth) ? 1.0 : std::tanh(wave_number * depth);
  return std::sqrt(g * wave_number * t);
}

double phase_celerity(double wave_number, double depth, double g) {
  return angular_frequency(wave_number, depth, g) / wave_number;
}

double group_velocity(double wave_number, double depth, double g) {
  const double c = phase_celerity(wave_number, depth, g);
  if (std::isinf(depth)) return c / 2;
  const double two_kd = 2 * wave_number * depth;
  // sinh overflows to inf in deep water, where the term vanishes anyway.
  return c / 2 * (1 + two_kd / std::sinh(two_kd));
}

RegularWave RegularWave::from_period(double height, double period, double depth, double g) {
  require_positive("wave height H", height);
  require_positive("wave period T", period);
  RegularWave w;
  w.height = height;
  w.depth = depth;
  w.g = g;
  w.omega = 2 * std::numbers::pi / period;
  w.wave_number = waves::wave_number(w.omega, depth, g);
  return w;
}

RegularWave RegularWave::from_wavelength(double height, double wavelength, double depth,
                                         double g) {
  require_positive("wave height H", height);
  require_positive("wavelength lambda", wavelength);
  RegularWave w;
  w.height = height;
  w.depth = depth;
  w.g = g;
  w.wave_number = 2 * std::numbers::pi / wavelength;
  w.omega = angular_frequency(w.wave_number, depth, g);
  return w;
}

double RegularWave::period() const { return 2 * std::numbers::pi / omega; }
double RegularWave::frequency() const { return omega / (2 * std::numbers::pi); }
double RegularWave::wavelength() const { return 2 * std::numbers::pi / wave_number; }

}  // namespace wecopt::waves
