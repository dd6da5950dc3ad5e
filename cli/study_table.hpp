#pragma once
// A study's results for the terminal or a spreadsheet: every evaluation
// (or every case, for a named list of cases) with its variables and
// figures, then the best design and the grid's main effects.
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

namespace wecopt::cli {

// `study` is what GET /studies/{id} answers. format: table, csv or json.
void write_study_results(std::ostream& out, const nlohmann::json& study, const std::string& format);

// One line: id, name, kind, state, progress and the best design.
std::string study_status_line(const nlohmann::json& study);

}  // namespace wecopt::cli
