#pragma once
// The strategy for a study's method, wrapped in multi-fidelity screening
// when the study has several resolutions.
#include <memory>

#include "strategy.hpp"

namespace wecopt::opt {

std::unique_ptr<Strategy> make_strategy(const StudySpec& spec, Ledger& ledger);

}  // namespace wecopt::opt
