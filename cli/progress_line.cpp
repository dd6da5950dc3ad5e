#include "progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wecopt::cli {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else std::snprintf(buf, sizeof buf, "%02ld:%02ld", t / 60, t % 60);
  return buf;
}

ProgressLine::ProgressLine(std::string label) : label_(std::move(label)), tty_(isatty(STDERR_FILENO)) {}

void ProgressLine::update(const Progress& p) {
  const double frac = p.end_time > 0 ? std::clamp(p.time / p.end_time, 0.0, 1.0) : 0;
  if (tty_) {
    const int width = 30, filled = static_cast<int>(frac * width);
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r%s [%s] %5.1f%%  t=%.3g/%.3g s  %.0f steps/s  ETA %s   ", label_.c_str(), bar.c_str(),
                 100 * frac, p.time, p.end_time, p.steps_per_second, format_duration(p.eta_seconds).c_str());
    std::fflush(stderr);
    drawn_ = true;
  } else if (p.wall_seconds - last_plain_ >= 10 || frac >= 1) {
    std::fprintf(stderr, "%s: %.1f%% t=%.4g/%.4g s step %ld, %.0f steps/s, ETA %s\n", label_.c_str(), 100 * frac,
                 p.time, p.end_time, p.step, p.steps_per_second, format_duration(p.eta_seconds).c_str());
    last_plain_ = p.wall_seconds;
  }
}

void ProgressLine::finish() {
  if (tty_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace wecopt::cli
