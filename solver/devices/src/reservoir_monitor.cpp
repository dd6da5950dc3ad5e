#include <cmath>

#include "wecopt/devices/device_figures.hpp"
#include "wecopt/devices/device_monitors.hpp"
#include "wecopt/solver/simulation_view.hpp"

namespace wecopt::devices {

namespace {

class ReservoirMonitor final : public SeriesMonitor {
 public:
  explicit ReservoirMonitor(ReservoirWatch w) : w_(w) {
    series_ = {{"time", "s", {}}, {"volume", "m^2", {}}, {"particles", "", {}}};
  }
  std::string name() const override { return overtopping_monitor_name; }

  void sample(const SimulationView& sim) override {
    const auto& p = sim.particles();
    std::size_t count = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == ParticleKind::fluid && p.x[i] > w_.crest_back_x) ++count;
    const double dx = sim.case_spec().dx;
    series_[0].values.push_back(sim.time());
    series_[1].values.push_back(static_cast<double>(count) * dx * dx);  // m / rho0 per particle
    series_[2].values.push_back(static_cast<double>(count));
  }

  nlohmann::json figures() const override {
    SeriesMap s;
    for (const auto& x : series_) s[x.name] = x.values;
    nlohmann::json in = {{"crest_back_x", w_.crest_back_x},
                         {"wave_height", w_.wave_height},
                         {"crest_freeboard", w_.crest_freeboard},
                         {"alpha_degrees", w_.alpha_degrees},
                         {"g", w_.g},
                         {"window_start", w_.window.start}};
    if (std::isfinite(w_.window.end)) in["window_end"] = w_.window.end;
    return overtopping_figures(in, s, w_.window);
  }

 private:
  ReservoirWatch w_;
};

}  // namespace

std::shared_ptr<Monitor> make_reservoir_monitor(const ReservoirWatch& watch) {
  return std::make_shared<ReservoirMonitor>(watch);
}

}  // namespace wecopt::devices
