#include "wecopt/waves/active_absorption.hpp"

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <istream>
#include <ostream>

#include "wecopt/waves/paddle_transfer.hpp"
#include "wecopt/waves/validation.hpp"

namespace wecopt::waves {

// The paddle velocity amplitude omega S / 2 that makes a wave of amplitude
// H / 2 is omega / (H/S) per metre of amplitude.
double flap_absorption_gain(double omega, double kd) { return omega / flap_stroke_ratio(kd); }
double piston_absorption_gain(double omega, double kd) { return omega / piston_stroke_ratio(kd); }

ActiveAbsorber::ActiveAbsorber(AbsorberSettings s) : s_(s) {
  require_positive("absorber gain", s.gain);
  require_positive("absorber celerity", s.celerity);
  require_positive("absorber drift time", s.drift_time);
  require_positive("absorber design period", s.period);
  if (!(s.probe_distance >= 0) || !(s.filter_time >= 0))
    throw std::invalid_argument("absorber probe distance and filter time must be >= 0");
}

double ActiveAbsorber::target_time(double t) const { return t - s_.probe_distance / s_.celerity - s_.filter_time; }

void ActiveAbsorber::observe(double t, double eta_measured, double probe_displacement,
                             double target_paddle_velocity) {
  if (!started_) {
    started_ = true;
    t_ = t;
    first_t_ = t;
    eta_filtered_ = eta_measured;
  }
  const double dt = t - t_;
  // The correction's displacement follows the velocity it was given for this interval.
  displacement_ += velocity_ * dt;
  const double before = eta_filtered_;
  if (dt > 0) eta_filtered_ += (eta_measured - eta_filtered_) * dt / (s_.filter_time + dt);
  t_ = t;
  // The probe rides with the paddle, X ahead of where the wave is made: to
  // first order it reads eta + X d(eta)/dx = eta - X (d(eta)/dt) / c, whose
  // mean G a^2 k / (2 omega) would otherwise be read as a reflection.
  const double rate = dt > 0 ? (eta_filtered_ - before) / dt : 0.0;
  const double at_fixed_point = eta_filtered_ + probe_displacement * rate / s_.celerity;
  const double raw = at_fixed_point - target_paddle_velocity / s_.gain;
  last_period_.push_back({t, raw * dt});
  last_period_sum_ += raw * dt;
  while (last_period_.front().first < t - s_.period) {
    last_period_sum_ -= last_period_.front().second;
    last_period_.pop_front();
  }
  const double span = std::min(s_.period, t - first_t_);
  eta_reflected_ = raw - (span > 0 ? last_period_sum_ / span : 0.0);
  // Acted on at once: the probe is within a few kernel radii of the paddle,
  // and a delay inside the loop (the paddle's own correction wave reaches
  // the probe and comes back through the controller) makes it ring.
  const double previous = velocity_;
  velocity_ = -s_.gain * eta_reflected_ - displacement_ / s_.drift_time;
  acceleration_ = dt > 0 ? (velocity_ - previous) / dt : 0;
}

TimeDerivatives ActiveAbsorber::correction(double t) const {
  if (!started_) return {};
  return {displacement_ + velocity_ * (t - t_), velocity_, acceleration_};
}

namespace {
template <class T>
void put(std::ostream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
void get(std::istream& i, T& v) {
  i.read(reinterpret_cast<char*>(&v), sizeof v);
}
}  // namespace

void ActiveAbsorber::save(std::ostream& out) const {
  put(out, started_), put(out, t_), put(out, displacement_), put(out, velocity_), put(out, acceleration_);
  put(out, eta_filtered_), put(out, eta_reflected_), put(out, first_t_), put(out, last_period_sum_);
  const std::uint64_t n = last_period_.size();
  put(out, n);
  for (std::size_t k = 0; k < n; ++k) put(out, last_period_[k].first), put(out, last_period_[k].second);
}

void ActiveAbsorber::load(std::istream& in) {
  get(in, started_), get(in, t_), get(in, displacement_), get(in, velocity_), get(in, acceleration_);
  get(in, eta_filtered_), get(in, eta_reflected_), get(in, first_t_), get(in, last_period_sum_);
  std::uint64_t n = 0;
  get(in, n);
  last_period_.clear();
  for (std::uint64_t k = 0; k < n && in; ++k) {
    double a = 0, b = 0;
    get(in, a), get(in, b);
    last_period_.push_back({a, b});
  }
}

}  // namespace wecopt::waves
