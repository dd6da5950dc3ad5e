#pragma once
// The readers of each device kind's parameters; device_section.cpp picks one.
#include <memory>

#include "wecopt/devices/analysis_window.hpp"
#include "wecopt/solver/case.hpp"
#include "wecopt/solver/field_reader.hpp"

namespace wecopt::devices {

void read_owc_device(FieldReader& r, Case& c);
void read_overtopping_device(FieldReader& r, Case& c);

// Pieces every device reads the same way.
struct IncidentWave {
  double H = 0, T = 0;
};
IncidentWave read_incident_wave(FieldReader& r);
AnalysisWindow read_analysis_window(FieldReader& r, const Case& c);
std::shared_ptr<const WallMotion> read_paddle_motion(FieldReader& r, const Case& c);
// The device's wave sets c_w (2.14) and the group velocity of the c0 rule
// when no waves section has.
void set_wave_speeds(Case& c, IncidentWave wave, double depth);

}  // namespace wecopt::devices
