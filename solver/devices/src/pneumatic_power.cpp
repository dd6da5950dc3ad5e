#include "wecopt/devices/pneumatic_power.hpp"

#include <cmath>
#include <stdexcept>

namespace wecopt::devices {

double PneumaticModel::damping_term() const {
  return damping * std::sqrt(air_density) / chamber_length;  // (5.5)
}

double PneumaticModel::pressure(double q) const {
  const double kq = damping_term() * q;
  return q > 0 ? kq * kq : -kq * kq;  // (5.4)
}

double PneumaticModel::power(double v) const {
  const double q = air_flux(v);
  return pressure(q) * q;
}

double mean_pneumatic_power(const PneumaticModel& m, const std::vector<double>& t, const std::vector<double>& v,
                            AnalysisWindow window) {
  std::vector<double> power(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) power[i] = std::isnan(v[i]) ? v[i] : m.power(v[i]);
  return mean_in_window(t, power, window);  // (5.2)
}

double energy_efficiency_index(const PneumaticModel& m, const std::vector<double>& t, const std::vector<double>& v,
                               AnalysisWindow window, double incident_power) {
  if (!(incident_power > 0)) throw std::invalid_argument("incident_power must be > 0 W/m");
  std::vector<double> v3(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) v3[i] = std::pow(std::abs(v[i]), 3);
  double ts = 0;
  const double integral = integrate_in_window(t, v3, window, &ts);
  if (!(ts > 0)) return std::nan("");
  return 100 * m.air_density * m.chamber_length * m.damping * m.damping * integral / (ts * incident_power);  // (5.7)
}

}  // namespace wecopt::devices
