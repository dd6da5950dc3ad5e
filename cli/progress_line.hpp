#pragma once
// Progress of a run on the terminal: a live bar on a TTY, plain periodic
// lines otherwise (logs, CI).
#include <string>

#include "wecopt/solver/run.hpp"

namespace wecopt::cli {

class ProgressLine {
 public:
  explicit ProgressLine(std::string label);
  void update(const Progress& p);
  void finish();

 private:
  std::string label_;
  bool tty_;
  double last_plain_ = -1e9;
  bool drawn_ = false;
};

std::string format_duration(double seconds);

}  // namespace wecopt::cli
