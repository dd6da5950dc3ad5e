#pragma once
// Zero-up-crossing analysis of an elevation record about its mean: a wave
// runs from one up-crossing to the next; its height is crest minus trough.
#include "wecopt/waves/uniform_record.hpp"

namespace wecopt::waves {

struct ZeroCrossingWaves {
  int count = 0;             // complete waves
  double mean_height = 0;    // m
  double mean_period = 0;    // s
  double max_height = 0;     // m
  double significant_height = 0;  // H1/3, mean of the highest third, m
};

// Crossing times by linear interpolation; crests and troughs by a parabola
// through the extreme sample and its neighbours, so sampling at 20 per
// period costs no more than 0.1 % of the height. Throws if the record holds
// no complete wave.
ZeroCrossingWaves zero_upcrossing_waves(const UniformRecord& record);

// The mean zero-up-crossing wave height.
double zero_upcrossing_height(const UniformRecord& record);

}  // namespace wecopt::waves
