#pragma once
// Figures of merit of a body's record (thesis sections 6.1.2 and 6.2.3):
// heave amplitude, mean absorbed power (6.11), efficiency (6.13) and
// capture width (6.14) of a point absorber; natural period and damping
// ratio of a roll decay, from the extinction curve (6.21)-(6.25) and from
// the logarithmic decrement.
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/solver/body_spec.hpp"

namespace wecopt {

// Mean of y over [t0, t1] by the trapezoid rule on the samples (t, y)
// that lie in it.
double window_mean(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1);

// The window of an analysis: from `from_time` to the last sample, cut to a
// whole number of periods (counted back from the end) when a period is given
// and at least one fits.
struct Window {
  double start = 0, end = 0;
  int periods = 0;  // 0: not cut
};
Window analysis_window(const std::vector<double>& t, double from_time, std::optional<double> period);

struct RollDecay {
  double equilibrium = 0;               // rad: the angle of the polygon as given (a symmetric body's rest)
  std::vector<double> amplitudes;       // deg, |extremum - equilibrium| of each single roll
  double period_fft = 0;                // s, the dominant tone of the record
  double period_crossings = 0;          // s, mean spacing of up-crossings
  double extinction_slope = 0;          // K_s: d(phi)/dn against phi_m, a least-squares line
  double extinction_intercept = 0;      // deg
  double log_decrement = 0;             // mean ln(a_k / a_{k+2})
  double damping_ratio_log = 0;         // delta / sqrt(4 pi^2 + delta^2)
  bool valid = false;                   // at least four single rolls were found
};
// `angle` in rad. Single rolls whose amplitude falls below 5 % of the first
// end the record (what follows is the noise of the still tank).
RollDecay analyse_roll_decay(const std::vector<double>& t, const std::vector<double>& angle, double from_time);

// (6.24)-(6.25): b = K_s T Delta g M / pi^2, zeta = b / (2 omega_n I').
double extinction_damping_ratio(const RollDecay& r, double metacentric_height, double g, double mass,
                                double inertia);

// The figures of one body from its series (time, z, angle, pto_power, ...),
// for summary.json.
struct BodyRecord {
  std::vector<double> time, x, z, angle, pto_power;
};
nlohmann::json body_figures(const BodySpec& spec, const BodyRecord& record, double mass, double inertia,
                            double rho, double g);

}  // namespace wecopt
