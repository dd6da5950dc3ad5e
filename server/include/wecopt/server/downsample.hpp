#pragma once
// Thins a time series for plotting: the samples are cut into buckets and
// each bucket keeps its smallest and largest value, in time order, so
// peaks (wave crests, slamming pressures) survive where plain striding
// would skip them.
#include <cstddef>
#include <vector>

namespace wecopt::server {

struct SeriesPoints {
  std::vector<double> time, values;
};

// At most max_points points (max_points >= 2); the series unchanged when
// it is short enough. `time` may be empty (then indices are used).
SeriesPoints downsample_min_max(const std::vector<double>& time, const std::vector<double>& values,
                                std::size_t max_points);

}  // namespace wecopt::server
