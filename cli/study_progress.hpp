#pragma once
// The terminal view of a study running locally: an overall bar (designs
// evaluated of those planned, cases by state, the best so far) and one line
// per running case. Redrawn in place on a TTY; on a log, printed whenever
// a case finishes.
#include <cstddef>
#include <string>
#include <vector>

#include "wecopt/db/records.hpp"

namespace wecopt::cli {

class StudyProgress {
 public:
  // planned: designs the study evaluates (0: count cases instead).
  StudyProgress(std::string label, std::size_t planned);
  void update(const db::StudyRecord& study, const std::vector<db::CaseRecord>& running);
  void finish();

 private:
  std::string label_;
  std::size_t planned_;
  bool tty_;
  int drawn_lines_ = 0;
  int last_finished_ = -1;
};

}  // namespace wecopt::cli
