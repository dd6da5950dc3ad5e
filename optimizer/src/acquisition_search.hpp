#pragma once
// Maximises an acquisition function over the unit box: seeded random
// candidates and NLopt's GN_DIRECT_L for the global picture, then LN_BOBYQA
// from the best few. Constraints are honoured by evaluating the function at
// the projection of each point onto the feasible set, so both stages stay
// unconstrained and the function stays continuous.
#include <functional>
#include <random>
#include <vector>

#include "design_space.hpp"

namespace wecopt::opt {

struct AcquisitionCandidate {
  std::vector<double> u;  // unit coordinates, feasible
  double value = 0;
};

// Candidates, best first, distinct; the caller takes the first it can use.
std::vector<AcquisitionCandidate> search_acquisition(const std::function<double(const std::vector<double>&)>& f,
                                                     const DesignSpace& space, std::mt19937_64& rng);

}  // namespace wecopt::opt
