#pragma once
// Linear wavemaker theory (Biesel): how large a paddle motion makes a wave of
// height H, for a flap hinged at the bottom and for a piston.
//
// Strokes here are horizontal paddle displacements at the still-water level.
// `s` of (2.15) is the half stroke (the amplitude); the Biesel full stroke of
// (2.19)-(2.20) is S = 2s.

namespace wecopt::waves {

// H / S of a flap hinged at the bottom, (2.19); Dean & Dalrymple (1991) eq. 6.15.
double flap_stroke_ratio(double kd);
// H / S of a piston, (2.20); Dean & Dalrymple (1991) eq. 6.14.
double piston_stroke_ratio(double kd);

// Half stroke s of a flap for a wave of amplitude H/2, (2.15).
double flap_half_stroke(double height, double kd);
// Flap angle amplitude theta0 = atan(s / d), (2.15).
double flap_angle_amplitude(double height, double kd, double depth);

// Displacement amplitude at the still-water level of one component H_i of an
// irregular sea: the coefficient of sin(w_i t + e_i) in (2.21) (flap) and
// (2.22) (piston).
double flap_component_amplitude(double height, double kd);
double piston_component_amplitude(double height, double kd);

// Linear wavemaker theory: a paddle at x = 0 moving as s sin(wt + e) sends
// out the progressive wave (H/2) cos(kx - wt - e), whose surface velocity is
// in phase with the paddle's velocity (the paddle's evanescent modes die out
// within a few depths). So the regular paddles here, e = pi/2, make
// (H/2) cos(kx - wt - pi/2) once the ramp is over.
inline double generated_wave_phase(double paddle_phase) { return -paddle_phase; }

}  // namespace wecopt::waves
