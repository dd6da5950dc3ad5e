#pragma once
// Lining a theoretical regular wave up with a measured record, so that an
// RMSE against theory, (5.8)/(6.20), measures the wave's shape and not the
// time the paddle's ramp and the travel to the gauge took.
#include "wecopt/waves/dispersion.hpp"
#include "wecopt/waves/uniform_record.hpp"

namespace wecopt::waves {

// The phase e in (-pi, pi] for which cos(kx - wt + e), the phase convention
// of AiryWave and StokesSecondOrder, has the record's phase at the wave's
// frequency, x being the gauge's position.
double matching_wave_phase(const UniformRecord& record, const RegularWave& wave, double x);

}  // namespace wecopt::waves
