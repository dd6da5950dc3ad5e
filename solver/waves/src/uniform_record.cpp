#include "wecopt/waves/uniform_record.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "wecopt/waves/validation.hpp"

namespace wecopt::waves {

double UniformRecord::mean() const {
  if (values.empty()) return 0;
  return std::accumulate(values.begin(), values.end(), 0.0) / values.size();
}

namespace {
void require_increasing(const std::vector<double>& t) {
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) {
      throw std::invalid_argument("time t[" + std::to_string(i) + "] = " + std::to_string(t[i]) +
                                  " must be greater than t[" + std::to_string(i - 1) +
                                  "]: sample times must increase strictly");
    }
  }
}
}  // namespace

bool needs_resampling(const std::vector<double>& t, double jitter_tolerance) {
  if (t.size() < 3) return false;
  const double dt = (t.back() - t.front()) / (t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (std::abs(t[i] - t[0] - dt * i) > jitter_tolerance * dt) return true;
  }
  return false;
}

UniformRecord make_uniform_record(const std::vector<double>& t, const std::vector<double>& y,
                                  double jitter_tolerance) {
  if (t.size() != y.size()) {
    throw std::invalid_argument("record: " + std::to_string(t.size()) + " times but " +
                                std::to_string(y.size()) + " values; they must be as many");
  }
  require_in_range("record sample count", t.size(), 4, 1e9);
  require_increasing(t);
  UniformRecord r;
  r.start_time = t.front();
  r.sample_interval = (t.back() - t.front()) / (t.size() - 1);
  if (!needs_resampling(t, jitter_tolerance)) {
    r.values = y;
    return r;
  }
  r.values.resize(t.size());
  std::size_t j = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double ti = r.time(i);
    while (j + 2 < t.size() && t[j + 1] < ti) ++j;
    const double w = std::clamp((ti - t[j]) / (t[j + 1] - t[j]), 0.0, 1.0);
    r.values[i] = (1 - w) * y[j] + w * y[j + 1];
  }
  return r;
}

UniformRecord discard_spin_up(const UniformRecord& record, double spin_up_end) {
  std::size_t first = 0;
  while (first < record.values.size() && record.time(first) < spin_up_end - 1e-9 * record.sample_interval)
    ++first;
  if (record.values.size() - first < 4) {
    throw std::invalid_argument("spin-up end " + std::to_string(spin_up_end) +
                                " s leaves fewer than 4 samples: it must be below " +
                                std::to_string(record.time(record.values.size() - 4)) + " s");
  }
  UniformRecord kept;
  kept.start_time = record.time(first);
  kept.sample_interval = record.sample_interval;
  kept.values.assign(record.values.begin() + first, record.values.end());
  return kept;
}

}  // namespace wecopt::waves
