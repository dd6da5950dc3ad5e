#include "wecopt/waves/paddle_transfer.hpp"

#include <cmath>

#include "wecopt/waves/validation.hpp"

// Every formula below is the thesis' expression divided through by
// cosh^2(kd), so that deep water (kd of 10 or more) neither overflows nor
// cancels: tanh(kd) and sech(kd) stay bounded.

namespace wecopt::waves {

namespace {
struct Hyperbolic {
  double kd, t, sech;
  explicit Hyperbolic(double kd_) : kd(kd_), t(std::tanh(kd_)), sech(1 / std::cosh(kd_)) {}
  // kd sinh(kd) - cosh(kd) + 1, over cosh(kd).
  double flap_moment() const { return kd * t - 1 + sech; }
  // sinh(kd) cosh(kd) + kd, over cosh^2(kd).
  double half_sinh2_plus_kd() const { return t + kd * sech * sech; }
};
}  // namespace

double flap_stroke_ratio(double kd) {
  require_positive("kd", kd);
  const Hyperbolic h(kd);
  return 4 * h.t / kd * h.flap_moment() / (2 * h.half_sinh2_plus_kd());  // (2.19)
}

double piston_stroke_ratio(double kd) {
  require_positive("kd", kd);
  const Hyperbolic h(kd);
  return 2 * h.t * h.t / h.half_sinh2_plus_kd();  // (2.20)
}

double flap_half_stroke(double height, double kd) {
  require_positive("wave height H", height);
  require_positive("kd", kd);
  const Hyperbolic h(kd);
  const double amplitude = height / 2;
  return amplitude * kd * h.half_sinh2_plus_kd() / (2 * h.flap_moment() * h.t);  // (2.15)
}

double flap_angle_amplitude(double height, double kd, double depth) {
  require_positive("depth", depth);
  return std::atan(flap_half_stroke(height, kd) / depth);  // (2.15)
}

double flap_component_amplitude(double height, double kd) {
  require_non_negative("component height H_i", height);
  require_positive("kd", kd);
  const Hyperbolic h(kd);
  return height * kd * 2 * h.half_sinh2_plus_kd() / (8 * h.t * h.flap_moment());  // (2.21)
}

double piston_component_amplitude(double height, double kd) {
  require_non_negative("component height H_i", height);
  require_positive("kd", kd);
  const Hyperbolic h(kd);
  return height * h.half_sinh2_plus_kd() / (4 * h.t * h.t);  // (2.22)
}

}  // namespace wecopt::waves
