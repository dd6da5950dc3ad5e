#include "wecopt/waves/zero_crossing.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace wecopt::waves {

namespace {

// Vertex value of the parabola through (i-1, i, i+1), i an extreme sample.
double parabolic_extreme(const std::vector<double>& y, std::size_t i) {
  if (i == 0 || i + 1 >= y.size()) return y[i];
  const double curvature = y[i - 1] - 2 * y[i] + y[i + 1];
  if (curvature == 0) return y[i];
  const double offset = std::clamp(0.5 * (y[i - 1] - y[i + 1]) / curvature, -0.5, 0.5);
  return y[i] - 0.25 * (y[i - 1] - y[i + 1]) * offset;
}

}  // namespace

ZeroCrossingWaves zero_upcrossing_waves(const UniformRecord& record) {
  std::vector<double> y(record.values);
  const double mean = record.mean();
  for (auto& v : y) v -= mean;

  std::vector<std::size_t> crossing;  // sample before each up-crossing
  std::vector<double> crossing_time;
  for (std::size_t i = 0; i + 1 < y.size(); ++i) {
    if (y[i] < 0 && y[i + 1] >= 0) {
      crossing.push_back(i);
      crossing_time.push_back(record.time(i) + record.sample_interval * (-y[i]) / (y[i + 1] - y[i]));
    }
  }
  if (crossing.size() < 2) {
    throw std::invalid_argument("record holds no complete zero-up-crossing wave: it needs two "
                                "up-crossings, found " + std::to_string(crossing.size()));
  }
  std::vector<double> heights;
  double period_sum = 0;
  for (std::size_t w = 0; w + 1 < crossing.size(); ++w) {
    const auto first = y.begin() + crossing[w] + 1, last = y.begin() + crossing[w + 1] + 1;
    const std::size_t crest = std::max_element(first, last) - y.begin();
    const std::size_t trough = std::min_element(first, last) - y.begin();
    heights.push_back(parabolic_extreme(y, crest) - parabolic_extreme(y, trough));
    period_sum += crossing_time[w + 1] - crossing_time[w];
  }
  ZeroCrossingWaves z;
  z.count = static_cast<int>(heights.size());
  for (double h : heights) z.mean_height += h / z.count;
  z.mean_period = period_sum / z.count;
  z.max_height = *std::max_element(heights.begin(), heights.end());
  std::sort(heights.begin(), heights.end(), std::greater<>());
  const std::size_t third = std::max<std::size_t>(1, heights.size() / 3);
  for (std::size_t i = 0; i < third; ++i) z.significant_height += heights[i] / third;
  return z;
}

double zero_upcrossing_height(const UniformRecord& record) {
  return zero_upcrossing_waves(record).mean_height;
}

}  // namespace wecopt::waves
