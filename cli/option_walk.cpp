#include "option_walk.hpp"

#include <cmath>
#include <cstdio>

#include "study_source.hpp"

namespace wecopt::cli {

bool walk_options(int argc, char** argv, const std::set<std::string>& allowed, const OptionWalk& walk) {
  bool help = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      help = true;
      continue;
    }
    if (a.size() < 2 || a[0] != '-') {
      walk.positional(a);
      continue;
    }
    if (walk.special && walk.special(a, i)) continue;
    if (!allowed.count(a)) {
      std::string list;
      for (const auto& x : allowed) list += (list.empty() ? "" : ", ") + x;
      throw CommandError("unknown option " + a + " (this command takes " + list + ")");
    }
    if (i + 1 >= argc) throw CommandError(a + " needs a value");
    walk.value(a, argv[++i]);
  }
  return help;
}

int integer_value(const std::string& option, const std::string& text, int lo, int hi) {
  try {
    std::size_t used = 0;
    const int n = std::stoi(text, &used);
    if (used == text.size() && n >= lo && n <= hi) return n;
  } catch (const std::exception&) {
  }
  throw CommandError(option + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got \"" +
                     text + "\")");
}

double number_value(const std::string& option, const std::string& text, double lo, double hi) {
  try {
    std::size_t used = 0;
    const double x = std::stod(text, &used);
    if (used == text.size() && std::isfinite(x) && x >= lo && x <= hi) return x;
  } catch (const std::exception&) {
  }
  char range[80];
  std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
  throw CommandError(option + " must be a number in " + range + " (got \"" + text + "\")");
}

}  // namespace wecopt::cli
