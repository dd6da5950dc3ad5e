#pragma once
// Active absorption at a paddle: the paddle moves so as to swallow the waves
// that come back to it (from a reflecting device, a beach), instead of
// reflecting them into the tank again. Without it a tank closed by a
// reflecting structure builds standing waves over the run, which is what a
// 150 s OWC run under a flap does.
//
// The controller is the one of Schaffer & Klopman (2000), in the form
// DualSPHysics uses (AWAS, Altomare et al. 2017): the elevation measured in
// front of the paddle minus the elevation of the wave the paddle is making
// is the reflected wave, and the paddle's still-water-level velocity gets
//   U_c(t) = -G eta_r(t),   G = omega / (H/S)(kd)
// from linear wavemaker theory at the design frequency: the paddle velocity
// that makes a wave of unit amplitude. In shallow water the flap's G is
// 2 sqrt(g/d) and the piston's sqrt(g/d), the long-wave gains of AWAS; at the
// design frequency G is exact for any depth, which matters in deep tanks
// such as Table 3.1's (kd = 2 pi).
//
// The elevation is measured at a probe that rides with the paddle, just
// clear of its kernel support, and is acted on at once: a probe further out
// puts the wave's travel time inside the loop (the paddle's own correction
// wave passes the probe and comes back through the controller), and with
// the gain G(omega) too large for the shorter waves the loop rings, as a
// first version with a fixed probe 5.6 m ahead of the OWC's flap did at a
// 2.5 s period. The riding probe reads eta + X d(eta)/dx; with
// d(eta)/dx = -(d(eta)/dt)/c for the waves leaving the paddle that term is
// taken out, else its mean G a^2 k / (2 omega) (0.15 m on the OWC's flap)
// reads as a reflection and the paddle drifts. The target elevation at the
// probe is the paddle's target velocity over G from probe_distance / c
// earlier.
// A first-order low-pass takes out the particle noise of the measurement.
// The reflected elevation's mean over the last design period is taken out
// (for a periodic record that removes its mean and nothing else), and the
// correction's displacement relaxes to zero over drift_time: the paddle
// must not wander off with the mean level near it (set-down, mass
// transport, the settling of the lattice), which no wave carries.
#include <iosfwd>
#include <utility>

#include "wecopt/waves/ring_buffer.hpp"
#include "wecopt/waves/time_signal.hpp"

namespace wecopt::waves {

struct AbsorberSettings {
  double gain = 0;            // G (1/s): paddle velocity per metre of reflected elevation
  double probe_distance = 0;  // m, from the paddle's face to the probe, which rides with it
  double celerity = 0;        // m/s, phase speed at the design frequency
  double filter_time = 0;     // s, of the low-pass on the measured elevation
  double drift_time = 0;      // s, over which the correction's displacement relaxes
  double period = 0;          // s, of the design wave: the mean is taken over it
};

// The gain of a flap or a piston for waves of angular frequency omega.
double flap_absorption_gain(double omega, double kd);
double piston_absorption_gain(double omega, double kd);

class ActiveAbsorber {
 public:
  explicit ActiveAbsorber(AbsorberSettings s);

  // The time whose target paddle velocity the probe's filtered record at t
  // should show: the wave made then has travelled to the probe, and the
  // low-pass lags by about its time constant.
  double target_time(double t) const;
  // After a step ends at time t: the elevation at the probe (from still
  // water), the probe's (the paddle's) displacement from its rest position,
  // and the still-water-level velocity of the paddle's own target motion at
  // target_time(t).
  void observe(double t, double eta_measured, double probe_displacement, double target_paddle_velocity);

  // The correction to the paddle's still-water-level displacement at a time
  // t' >= the last observation: its value, rate and acceleration. It is
  // linear in t' between observations, so the walls placed within a step
  // move continuously.
  TimeDerivatives correction(double t) const;
  // The reflected elevation the controller acts on, for the records.
  double reflected_elevation() const { return eta_reflected_; }
  const AbsorberSettings& settings() const { return s_; }

  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  AbsorberSettings s_;
  bool started_ = false;
  double t_ = 0;               // time of the last observation
  double first_t_ = 0;
  double displacement_ = 0;    // X_c(t_)
  double velocity_ = 0;        // dX_c/dt over [t_, next observation]
  double acceleration_ = 0;    // change of velocity_ per time at the last update
  double eta_filtered_ = 0;    // low-passed measured elevation
  double eta_reflected_ = 0;
  // (t, eta_r dt) over the last period, and their sum: the running mean.
  RingBuffer<std::pair<double, double>> last_period_;
  double last_period_sum_ = 0;
};

}  // namespace wecopt::waves
