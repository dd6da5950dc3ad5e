#include "wecopt/server/downsample.hpp"

#include <algorithm>

namespace wecopt::server {

SeriesPoints downsample_min_max(const std::vector<double>& time, const std::vector<double>& values,
                                std::size_t max_points) {
  const std::size_t n = values.size();
  auto t = [&](std::size_t i) { return i < time.size() ? time[i] : static_cast<double>(i); };
  SeriesPoints out;
  if (n <= max_points) {
    for (std::size_t i = 0; i < n; ++i) out.time.push_back(t(i)), out.values.push_back(values[i]);
    return out;
  }
  const std::size_t buckets = std::max<std::size_t>(1, max_points / 2);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = b * n / buckets, hi = (b + 1) * n / buckets;
    if (lo >= hi) continue;
    const auto first = values.begin() + static_cast<std::ptrdiff_t>(lo);
    const auto last = values.begin() + static_cast<std::ptrdiff_t>(hi);
    const std::size_t imin = static_cast<std::size_t>(std::min_element(first, last) - values.begin());
    const std::size_t imax = static_cast<std::size_t>(std::max_element(first, last) - values.begin());
    for (std::size_t i : {std::min(imin, imax), std::max(imin, imax)}) {
      out.time.push_back(t(i));
      out.values.push_back(values[i]);
      if (imin == imax) break;
    }
  }
  return out;
}

}  // namespace wecopt::server
