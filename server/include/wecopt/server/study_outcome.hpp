#pragma once
// What a driven study's results show, as JSON: every evaluation with its
// variables, figures and cases, the best design, the convergence history,
// the main effect of each variable (grids) and the fidelity report
// (multi-fidelity). Saved with the study; GET /studies/{id} and
// `wecopt results` show it.
#include <cstdint>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/optimizer/study_driver.hpp"

namespace wecopt::server {

using CasesOfPoint = std::map<opt::PointId, std::vector<std::int64_t>>;

nlohmann::json study_outcome_json(const opt::StudyDriver& driver, const CasesOfPoint& cases);

}  // namespace wecopt::server
