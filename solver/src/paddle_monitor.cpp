#include "wecopt/solver/monitor.hpp"
#include "wecopt/solver/paddle_motion.hpp"
#include "wecopt/solver/simulation_view.hpp"

namespace wecopt {

namespace {

class PaddleMonitor final : public SeriesMonitor {
 public:
  PaddleMonitor(std::shared_ptr<const PaddleMotion> paddle, nlohmann::json wave)
      : paddle_(std::move(paddle)), wave_(std::move(wave)) {
    series_ = {{"time", "s", {}}, {"swl_displacement", "m", {}}, {"swl_velocity", "m/s", {}}};
  }
  std::string name() const override { return "paddle"; }
  void sample(const SimulationView& sim) override {
    const auto x = paddle_->swl_displacement(sim.time());
    series_[0].values.push_back(sim.time());
    series_[1].values.push_back(x.value);
    series_[2].values.push_back(x.rate);
  }
  nlohmann::json figures() const override { return {{"kind", "paddle"}, {"wave", wave_}}; }

 private:
  std::shared_ptr<const PaddleMotion> paddle_;
  nlohmann::json wave_;
};

}  // namespace

std::shared_ptr<Monitor> make_paddle_monitor(std::shared_ptr<const PaddleMotion> paddle, const nlohmann::json& wave) {
  return std::make_shared<PaddleMonitor>(std::move(paddle), wave);
}

}  // namespace wecopt
