#pragma once
// Space-filling designs in the unit box: a Latin hypercube (one point in
// each of n equal slices of every axis) chosen among `candidates` random
// ones for the largest smallest pairwise distance (maximin; Johnson, Moore
// and Ylvisaker 1990, J. Stat. Plan. Inference 26).
#include <cstdint>
#include <vector>

namespace wecopt::opt {

std::vector<std::vector<double>> maximin_latin_hypercube(std::size_t points, std::size_t dimension,
                                                         std::uint64_t seed, std::size_t candidates = 64);

// Smallest Euclidean distance between two points of a design.
double minimum_distance(const std::vector<std::vector<double>>& design);

}  // namespace wecopt::opt
