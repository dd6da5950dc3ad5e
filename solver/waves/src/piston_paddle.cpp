#include "wecopt/waves/piston_paddle.hpp"

#include <numbers>

#include "wecopt/waves/paddle_transfer.hpp"

namespace wecopt::waves {

PistonPaddle::PistonPaddle(HarmonicSeries displacement, TanhRamp ramp)
    : displacement_(std::move(displacement)), ramp_(ramp) {}

PistonPaddle PistonPaddle::regular(const RegularWave& wave) {
  const double half_stroke = wave.height / piston_stroke_ratio(wave.kd()) / 2;  // (2.20), s = S/2
  return PistonPaddle(HarmonicSeries({{half_stroke, wave.omega, std::numbers::pi / 2}}),
                      TanhRamp(wave.omega));
}

PistonPaddle PistonPaddle::irregular(const IrregularSea& sea, double ramp_rate) {
  std::vector<Harmonic> terms;
  for (const auto& c : sea.components) {
    const double s = piston_component_amplitude(2 * c.amplitude, c.wave_number * sea.depth);  // (2.22)
    terms.push_back({s, c.omega, c.phase});
  }
  return PistonPaddle(HarmonicSeries(std::move(terms)), TanhRamp(ramp_rate));
}

WallPointKinematics PistonPaddle::wall_point(const Eigen::Vector2d& r0, double t,
                                             const TimeDerivatives& correction) const {
  TimeDerivatives x = displacement(t);
  x.value += correction.value, x.rate += correction.rate, x.acceleration += correction.acceleration;
  WallPointKinematics k;
  k.position = r0 + Eigen::Vector2d(x.value, 0);
  k.velocity = {x.rate, 0};
  k.acceleration = {x.acceleration, 0};
  return k;
}

}  // namespace wecopt::waves
