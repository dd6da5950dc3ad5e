#include <cmath>

#include "device_section.hpp"
#include "wecopt/devices/register_devices.hpp"
#include "wecopt/waves/dispersion.hpp"

namespace wecopt::devices {

IncidentWave read_incident_wave(FieldReader& r) {
  IncidentWave w;
  r.object("wave", true, [&](FieldReader& q) {
    w.H = q.number("H", std::nullopt, 1e-6, 100.0);
    w.T = q.number("T", std::nullopt, 1e-3, 100.0);
  });
  return w;
}

AnalysisWindow read_analysis_window(FieldReader& r, const Case& c) {
  AnalysisWindow w{0, c.end_time};
  r.object("analysis", false, [&](FieldReader& a) {
    w.start = a.number("start", 0.0, 0.0, c.end_time);
    w.end = a.number("end", c.end_time, 0.0, c.end_time);
    if (w.end <= w.start) a.fail("end", "must be after start = " + std::to_string(w.start) + " s");
  });
  return w;
}

std::shared_ptr<const WallMotion> read_paddle_motion(FieldReader& r, const Case& c) {
  std::shared_ptr<const WallMotion> motion;
  r.object("paddle", false, [&](FieldReader& p) {
    if (p.has("motion")) p.object("motion", true, [&](FieldReader& m) { motion = make_motion(m, c); });
  });
  return motion;
}

void set_wave_speeds(Case& c, IncidentWave wave, double depth) {
  if (c.wave_celerity > 0 || c.max_group_velocity > 0) return;
  const auto rw = waves::RegularWave::from_period(wave.H, wave.T, depth, std::abs(c.gravity.z));
  c.wave_celerity = waves::phase_celerity(rw.wave_number, depth, rw.g);
  c.max_group_velocity = waves::group_velocity(rw.wave_number, depth, rw.g);
}

void register_devices() {
  // Stage -1: the device builds the paddle wall before the waves section
  // (stage 0) looks for paddles to drive.
  register_case_section("device", [](FieldReader& r, Case& c) {
    const std::string kind = r.string("kind", std::nullopt, {"owc", "overtopping"});
    if (kind == "owc") read_owc_device(r, c);
    else if (kind == "overtopping") read_overtopping_device(r, c);
  }, -1);
}

}  // namespace wecopt::devices
