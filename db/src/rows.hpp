#pragma once
// How rows of studies and cases are selected and read, shared by the store's
// files so that every query returns records of the same shape.
#include "wecopt/db/records.hpp"
#include "wecopt/db/sqlite.hpp"

namespace wecopt::db::rows {

// Per-study counts and the derived state, computed in SQL so that listing
// can filter and page on them. Use as "WITH counts AS (...) SELECT <study
// columns> FROM studies s LEFT JOIN counts c ON c.study_id = s.id".
extern const char* const study_counts_cte;
extern const char* const study_columns;
StudyRecord read_study(const Statement& s);

// Every case column but case_json, prefixed with "c."; the first column
// after them is number case_column_count.
extern const char* const case_columns;
constexpr int case_column_count = 23;
CaseRecord read_case(const Statement& s);  // columns as in case_columns

}  // namespace wecopt::db::rows
