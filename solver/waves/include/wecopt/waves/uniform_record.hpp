#pragma once
// A time series sampled at a fixed interval: the input of every analysis.
#include <vector>

namespace wecopt::waves {

struct UniformRecord {
  double start_time = 0;       // s, time of values[0]
  double sample_interval = 0;  // s
  std::vector<double> values;

  double time(std::size_t i) const { return start_time + sample_interval * i; }
  double duration() const { return sample_interval * values.size(); }
  double sample_rate() const { return 1 / sample_interval; }
  double mean() const;
};

// Builds a record from samples (t_i, y_i), t strictly increasing. If the
// intervals vary by more than `jitter_tolerance` of their mean (an SPH
// output step that lands on the first step after each output time), the
// samples are linearly interpolated onto the uniform grid.
UniformRecord make_uniform_record(const std::vector<double>& t, const std::vector<double>& y,
                                  double jitter_tolerance = 1e-3);

// True when make_uniform_record would have to resample these times.
bool needs_resampling(const std::vector<double>& t, double jitter_tolerance = 1e-3);

// The part of the record from `spin_up_end` (an absolute time) on.
UniformRecord discard_spin_up(const UniformRecord& record, double spin_up_end);

}  // namespace wecopt::waves
