#include "ensemble.hpp"

#include <cmath>

namespace wecopt::validation {

SeedStatistics seed_statistics(const std::vector<double>& values) {
  SeedStatistics s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  for (double v : values) s.mean += v;
  s.mean /= s.count;
  if (s.count < 2) return s;
  double ss = 0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / (s.count - 1));
  return s;
}

const char* to_string(Separation s) {
  switch (s) {
    case Separation::beyond_spread: return "beyond the spread";
    case Separation::within_spread: return "within the spread";
    case Separation::no_spread: return "no spread measured";
  }
  return "?";
}

Separation separation(const SeedStatistics& a, const SeedStatistics& b) {
  if (!a.sd || !b.sd) return Separation::no_spread;
  const double se = std::sqrt(*a.sd * *a.sd / a.count + *b.sd * *b.sd / b.count);
  return std::abs(a.mean - b.mean) > 2 * se ? Separation::beyond_spread : Separation::within_spread;
}

}  // namespace wecopt::validation
