#include "wecopt/solver/wave_energy_monitor.hpp"

#include <cmath>

#include "wecopt/solver/simulation_view.hpp"

namespace wecopt {

namespace {

class WaveEnergyMonitor final : public SeriesMonitor {
 public:
  WaveEnergyMonitor(EnergyWindow w, nlohmann::json target) : window_(std::move(w)), target_(std::move(target)) {
    series_ = {{"time", "s", {}}, {"kinetic", "J/m^2", {}}, {"potential", "J/m^2", {}}, {"energy", "J/m^2", {}}};
  }
  std::string name() const override { return window_.name; }

  void sample(const SimulationView& sim) override {  // (3.2)
    const auto& p = sim.particles();
    const auto& c = sim.case_spec();
    const double m = c.particle_mass(), g = std::abs(c.gravity.z);
    const double lo = window_.x_center - window_.width / 2, hi = window_.x_center + window_.width / 2;
    double kinetic = 0, potential = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::fluid || p.x[i] < lo || p.x[i] >= hi) continue;
      kinetic += 0.5 * m * (p.u[i] * p.u[i] + p.w[i] * p.w[i]);
      potential += m * g * (p.z[i] - p.z0[i]);
    }
    series_[0].values.push_back(sim.time());
    series_[1].values.push_back(kinetic / window_.width);
    series_[2].values.push_back(potential / window_.width);
    series_[3].values.push_back((kinetic + potential) / window_.width);
  }

  nlohmann::json figures() const override {
    return {{"kind", "wave_energy"}, {"x", window_.x_center}, {"width", window_.width}, {"wave", target_}};
  }

 private:
  EnergyWindow window_;
  nlohmann::json target_;
};

}  // namespace

std::shared_ptr<Monitor> make_wave_energy_monitor(const EnergyWindow& window, const nlohmann::json& target) {
  return std::make_shared<WaveEnergyMonitor>(window, target);
}

}  // namespace wecopt
