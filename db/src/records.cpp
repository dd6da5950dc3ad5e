#include "wecopt/db/records.hpp"

#include <algorithm>

namespace wecopt::db {

const char* to_string(CaseState s) {
  switch (s) {
    case CaseState::queued: return "queued";
    case CaseState::running: return "running";
    case CaseState::succeeded: return "succeeded";
    case CaseState::failed: return "failed";
    case CaseState::cancelled: return "cancelled";
  }
  return "failed";
}

std::optional<CaseState> case_state_from_string(const std::string& s) {
  for (CaseState c : {CaseState::queued, CaseState::running, CaseState::succeeded,
                      CaseState::failed, CaseState::cancelled})
    if (s == to_string(c)) return c;
  return std::nullopt;
}

bool is_terminal(CaseState s) {
  return s == CaseState::succeeded || s == CaseState::failed || s == CaseState::cancelled;
}

double CaseRecord::progress() const {
  if (state == CaseState::succeeded) return 1.0;
  return end_time > 0 ? std::clamp(sim_time / end_time, 0.0, 1.0) : 0.0;
}

}  // namespace wecopt::db
