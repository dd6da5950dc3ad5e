#include "wecopt/solver/wall_penetration_monitor.hpp"

#include <algorithm>

#include "wecopt/solver/geometry.hpp"
#include "wecopt/solver/simulation_view.hpp"

namespace wecopt {

namespace {

enum Column { time_s, in_solids };

class WallPenetrationMonitor final : public SeriesMonitor {
 public:
  WallPenetrationMonitor() { series_ = {{"time", "s", {}}, {"fluid_in_solids", "1", {}}}; }
  std::string name() const override { return "wall_penetration"; }

  // Also after a restart, where the series come from the checkpoint.
  void start(const SimulationView& sim) override { find_fixed_walls(sim.case_spec()); }

  void sample(const SimulationView& sim) override {
    const auto& c = sim.case_spec();
    const auto& p = sim.particles();
    const real threshold = c.dx;
    std::size_t count = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::fluid) continue;
      const Vec2 r{p.x[i], p.z[i]};
      for (const auto& b : boxes_) {
        if (r.x < b.lo.x || r.x > b.hi.x || r.z < b.lo.z || r.z > b.hi.z) continue;
        if (wall_depth(c.walls[b.wall], r) > threshold) {
          ++count;
          break;
        }
      }
    }
    series_[time_s].values.push_back(sim.time());
    series_[in_solids].values.push_back(static_cast<double>(count));
  }

  void restore_series(const std::vector<Series>& s) override {
    if (s.size() == series_.size()) series_ = s;
  }

  nlohmann::json figures() const override {
    const auto& t = series_[time_s].values;
    const auto& n = series_[in_solids].values;
    if (t.empty()) return {{"kind", "wall_penetration"}};
    const auto first = std::find_if(n.begin(), n.end(), [](double v) { return v > 0; });
    nlohmann::json j = {{"kind", "wall_penetration"},
                        {"peak_fluid_in_solids", *std::max_element(n.begin(), n.end())},
                        {"final_fluid_in_solids", n.back()},
                        {"first_at", nullptr}};
    if (first != n.end()) j["first_at"] = t[static_cast<std::size_t>(first - n.begin())];
    return j;
  }

 private:
  // A fixed wall's bounding box grown by its thickness and one spacing: a
  // particle outside it is in no solid of that wall.
  struct Box {
    std::size_t wall;
    Vec2 lo, hi;
  };
  void find_fixed_walls(const Case& c) {
    boxes_.clear();
    for (std::size_t w = 0; w < c.walls.size(); ++w) {
      const auto& wall = c.walls[w];
      if (wall.motion || wall.points.empty()) continue;
      Box b{w, wall.points.front(), wall.points.front()};
      for (auto q : wall.points) {
        b.lo = {std::min(b.lo.x, q.x), std::min(b.lo.z, q.z)};
        b.hi = {std::max(b.hi.x, q.x), std::max(b.hi.z, q.z)};
      }
      const real grow = (wall.layers + 1) * c.dx;
      b.lo -= Vec2{grow, grow};
      b.hi += Vec2{grow, grow};
      boxes_.push_back(b);
    }
  }
  std::vector<Box> boxes_;
};

}  // namespace

std::shared_ptr<Monitor> make_wall_penetration_monitor() { return std::make_shared<WallPenetrationMonitor>(); }

}  // namespace wecopt
