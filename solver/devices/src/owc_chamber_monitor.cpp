#include <cmath>
#include <limits>

#include "wecopt/devices/device_figures.hpp"
#include "wecopt/devices/device_monitors.hpp"
#include "wecopt/solver/simulation_view.hpp"

namespace wecopt::devices {

namespace {

class OwcChamberMonitor final : public SeriesMonitor {
 public:
  explicit OwcChamberMonitor(OwcChamberWatch w) : w_(std::move(w)) {
    series_ = {{"time", "s", {}},  {"eta", "m", {}},      {"v", "m/s", {}},         {"q", "m^2/s", {}},
               {"p_air", "Pa", {}}, {"power", "W/m", {}}, {"surface_particles", "", {}}};
  }
  std::string name() const override { return owc_chamber_monitor_name; }

  void start(const SimulationView& sim) override {
    if (has_reference_) return;
    reference_ = elevation(sim);
    has_reference_ = true;
  }

  void sample(const SimulationView& sim) override {
    const auto& p = sim.particles();
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::fluid || !p.free_surface[i]) continue;
      if (p.x[i] <= w_.chamber_start_x || p.x[i] >= w_.chamber_end_x || p.z[i] <= w_.lip_z) continue;
      sum += p.w[i];
      ++count;
    }
    const double v = count ? sum / count : std::numeric_limits<double>::quiet_NaN();
    const double q = w_.pneumatics.air_flux(v);
    series_[0].values.push_back(sim.time());
    series_[1].values.push_back(elevation(sim) - reference_);
    series_[2].values.push_back(v);
    series_[3].values.push_back(q);
    series_[4].values.push_back(w_.pneumatics.pressure(q));
    series_[5].values.push_back(w_.pneumatics.power(v));
    series_[6].values.push_back(static_cast<double>(count));
  }

  nlohmann::json figures() const override {
    SeriesMap s;
    for (const auto& x : series_) s[x.name] = x.values;
    return owc_chamber_figures(inputs(), s, w_.window);
  }
  nlohmann::json save() const override { return {{"reference", reference_}}; }
  void restore(const nlohmann::json& state) override {
    reference_ = state.at("reference");
    has_reference_ = true;
  }

 private:
  double elevation(const SimulationView& sim) const {
    double sum = 0;
    int n = 0;
    for (double f : {0.25, 0.5, 0.75}) {
      const double z = sim.surface_elevation(w_.chamber_start_x + f * (w_.chamber_end_x - w_.chamber_start_x));
      if (std::isfinite(z)) sum += z, ++n;
    }
    return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
  }
  nlohmann::json inputs() const {
    nlohmann::json in = {{"chamber_length", w_.pneumatics.chamber_length},
                         {"damping", w_.pneumatics.damping},
                         {"air_density", w_.pneumatics.air_density},
                         {"incident_power", w_.incident_power},
                         {"wave", w_.wave},
                         {"chamber_x", {w_.chamber_start_x, w_.chamber_end_x}},
                         {"lip_z", w_.lip_z},
                         {"window_start", w_.window.start}};
    if (std::isfinite(w_.window.end)) in["window_end"] = w_.window.end;
    return in;
  }

  OwcChamberWatch w_;
  double reference_ = 0;
  bool has_reference_ = false;
};

}  // namespace

std::shared_ptr<Monitor> make_owc_chamber_monitor(const OwcChamberWatch& watch) {
  return std::make_shared<OwcChamberMonitor>(watch);
}

}  // namespace wecopt::devices
