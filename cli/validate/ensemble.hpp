#pragma once
// A row judged on an ensemble: the same cases run with seeds of
// `initial_perturbation` (`wecopt validate --seeds N`), each figure the
// seeds' mean with their standard deviation; and a report set beside an
// earlier one (`--baseline`), each difference weighed against the two
// ensembles' standard error, so a scheme or option is called better only
// where the difference exceeds what the seeds alone move.
#include <optional>
#include <vector>

namespace wecopt::validation {

struct SeedStatistics {
  double mean = 0;
  std::optional<double> sd;  // the sample standard deviation, from 2 values on
  int count = 0;
};
SeedStatistics seed_statistics(const std::vector<double>& values);

// The two-standard-error rule of the whole product (the heat map's, `wecopt
// compare`'s): the difference of the means against 2 sqrt(sd_a^2 / n_a +
// sd_b^2 / n_b). Without a spread on either side the difference cannot be
// weighed.
enum class Separation { beyond_spread, within_spread, no_spread };
const char* to_string(Separation s);
Separation separation(const SeedStatistics& a, const SeedStatistics& b);

}  // namespace wecopt::validation
