#pragma once
// The numerical wave tank (thesis sections 2.2 and 3.2): flap and piston
// paddles as wall motions, the "waves" case section that drives them, the
// damping zone and the wave-energy monitor.
//
// Case sections and motion types must be registered before parse_case
// reads a case that uses them: the CLI, the service and the tests call
// register_wave_tank() once at start-up (it is idempotent and thread-safe).
namespace wecopt {

class FieldReader;
struct Case;

void register_wave_tank();

// The "waves" section itself (waves_section.cpp).
void read_waves_section(FieldReader& r, Case& c);

}  // namespace wecopt
