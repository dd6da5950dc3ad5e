#pragma once
// A catalogue row's checks judged against its finished runs: each figure
// read, set beside its reference, and judged against the tier's band.
#include "catalogue.hpp"
#include "report.hpp"
#include "run_figures.hpp"

namespace wecopt::validation {

// `runs` holds the row's variants that ran in `tier`. A row that does not
// run in the tier lists its checks as not run.
RowResult evaluate_row(const Row& row, Tier tier, RunsByVariant& runs);

// The same row over an ensemble: `seeds[k]` the runs of seed k (seed 0 the
// unperturbed case). Each check's value and reference are the means over the
// seeds that gave one, judged on the mean; `seed_values` and `seed_sd` say
// how far the seeds spread. Every seed's cases are in the row's costs.
RowResult evaluate_row(const Row& row, Tier tier, std::vector<RunsByVariant>& seeds);

}  // namespace wecopt::validation
