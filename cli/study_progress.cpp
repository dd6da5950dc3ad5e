#include "study_progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace wecopt::cli {
namespace {

std::string bar(double frac, int width) {
  const int filled = static_cast<int>(std::clamp(frac, 0.0, 1.0) * width);
  std::string b(filled, '#');
  b.resize(width, '.');
  return b;
}

}  // namespace

StudyProgress::StudyProgress(std::string label, std::size_t planned)
    : label_(std::move(label)), planned_(planned), tty_(isatty(STDERR_FILENO)) {}

void StudyProgress::update(const db::StudyRecord& s, const std::vector<db::CaseRecord>& running) {
  const auto& n = s.counts;
  const int finished = n.succeeded + n.failed + n.cancelled;
  if (!tty_ && finished == last_finished_) return;
  last_finished_ = finished;

  std::vector<std::string> lines;
  char buf[512];
  double frac = s.progress;
  std::string done_text;
  if (planned_ > 0) {
    const int evaluations = s.outcome.is_object() ? s.outcome.value("evaluations", 0) : 0;
    frac = static_cast<double>(evaluations) / planned_;
    done_text = std::to_string(evaluations) + "/" + std::to_string(planned_) + " designs";
  } else {
    done_text = std::to_string(finished) + "/" + std::to_string(n.total()) + " cases";
  }
  std::snprintf(buf, sizeof buf, "%s [%s] %5.1f%%  %s  cases: %d queued, %d running, %d done, %d failed",
                label_.c_str(), bar(frac, 30).c_str(), 100 * std::min(frac, 1.0), done_text.c_str(),
                n.queued, n.running, n.succeeded, n.failed + n.cancelled);
  std::string head = buf;
  if (s.outcome.is_object() && s.outcome.contains("best") && !s.outcome["best"].is_null()) {
    const auto& b = s.outcome["best"];
    head += "  best " + b["variables"].dump() + " = " + b["objective"].dump();
  }
  lines.push_back(head);
  for (const auto& c : running) {
    std::snprintf(buf, sizeof buf, "  case %-5lld [%s] %5.1f%%  t=%.3g/%.3g s  %s",
                  static_cast<long long>(c.id), bar(c.progress(), 20).c_str(), 100 * c.progress(),
                  c.sim_time, c.end_time, c.name.c_str());
    lines.push_back(buf);
  }
  if (tty_) {
    if (drawn_lines_ > 0) std::fprintf(stderr, "\x1b[%dA", drawn_lines_);
    std::fprintf(stderr, "\x1b[J");
  }
  for (const auto& l : lines) std::fprintf(stderr, "%s\n", l.c_str());
  std::fflush(stderr);
  drawn_lines_ = static_cast<int>(lines.size());
}

void StudyProgress::finish() { drawn_lines_ = 0; }

}  // namespace wecopt::cli
