#include "wecopt/solver/wave_energy_monitor.hpp"

#include <cmath>
#include <unordered_map>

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
    if (!referenced_ && sim.time() >= window_.reference_time) {
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == ParticleKind::fluid) reference_z_[p.id[i]] = p.z[i];
      referenced_ = true;
    }
    double kinetic = 0, potential = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::fluid || p.x[i] < lo || p.x[i] >= hi) continue;
      kinetic += 0.5 * m * (p.u[i] * p.u[i] + p.w[i] * p.w[i]);
      const auto ref = referenced_ ? reference_z_.find(p.id[i]) : reference_z_.end();
      potential += m * g * (p.z[i] - (ref != reference_z_.end() ? ref->second : p.z0[i]));
    }
    series_[0].values.push_back(sim.time());
    series_[1].values.push_back(kinetic / window_.width);
    series_[2].values.push_back(potential / window_.width);
    series_[3].values.push_back((kinetic + potential) / window_.width);
  }

  nlohmann::json figures() const override {
    return {{"kind", "wave_energy"}, {"x", window_.x_center}, {"width", window_.width},
            {"reference_time", window_.reference_time}, {"wave", target_}};
  }
  nlohmann::json save() const override {
    nlohmann::json ids = nlohmann::json::array(), z = nlohmann::json::array();
    for (const auto& [id, h] : reference_z_) ids.push_back(id), z.push_back(h);
    return {{"referenced", referenced_}, {"ids", ids}, {"z", z}};
  }
  void restore(const nlohmann::json& s) override {
    referenced_ = s.value("referenced", false);
    reference_z_.clear();
    if (s.contains("ids"))
      for (std::size_t k = 0; k < s["ids"].size(); ++k) reference_z_[s["ids"][k].get<int>()] = s["z"][k].get<double>();
  }

 private:
  EnergyWindow window_;
  nlohmann::json target_;
  bool referenced_ = false;
  std::unordered_map<int, double> reference_z_;  // particle id -> still-water height
};

}  // namespace

std::shared_ptr<Monitor> make_wave_energy_monitor(const EnergyWindow& window, const nlohmann::json& target) {
  return std::make_shared<WaveEnergyMonitor>(window, target);
}

}  // namespace wecopt
