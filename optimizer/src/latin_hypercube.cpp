#include "latin_hypercube.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace wecopt::opt {

double minimum_distance(const std::vector<std::vector<double>>& design) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < design.size(); ++i)
    for (std::size_t j = i + 1; j < design.size(); ++j) {
      double d2 = 0;
      for (std::size_t k = 0; k < design[i].size(); ++k) d2 += (design[i][k] - design[j][k]) * (design[i][k] - design[j][k]);
      best = std::min(best, std::sqrt(d2));
    }
  return best;
}

std::vector<std::vector<double>> maximin_latin_hypercube(std::size_t points, std::size_t dimension,
                                                         std::uint64_t seed, std::size_t candidates) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  std::vector<std::vector<double>> best;
  double best_distance = -1;
  for (std::size_t c = 0; c < std::max<std::size_t>(1, candidates); ++c) {
    std::vector<std::vector<double>> design(points, std::vector<double>(dimension));
    for (std::size_t k = 0; k < dimension; ++k) {
      std::vector<std::size_t> slice(points);
      std::iota(slice.begin(), slice.end(), 0);
      std::shuffle(slice.begin(), slice.end(), rng);
      for (std::size_t i = 0; i < points; ++i) design[i][k] = (double(slice[i]) + jitter(rng)) / double(points);
    }
    const double d = points > 1 ? minimum_distance(design) : 0.0;
    if (d > best_distance) best_distance = d, best = std::move(design);
  }
  return best;
}

}  // namespace wecopt::opt
