#pragma once
// Store records as the API shows them.
#include <nlohmann/json.hpp>

#include "wecopt/db/records.hpp"

namespace wecopt::server {

nlohmann::json study_json(const db::StudyRecord& s);
// A study as GET /studies/{id} shows it: a driven study adds its spec,
// history, convergence, main effects and fidelity report.
nlohmann::json study_detail_json(const db::StudyRecord& s);
// A case as listed: state, progress, timings and figures, no case JSON.
nlohmann::json case_summary_json(const db::CaseRecord& c);
// A case in full: the summary plus its case JSON and artifacts.
nlohmann::json case_detail_json(const db::CaseRecord& c);

}  // namespace wecopt::server
