#pragma once
// The walk over a command's words that every option parser shares:
// "--help" / "-h", positional words, and "--option VALUE" pairs checked
// against the options the command takes.
#include <functional>
#include <set>
#include <string>

namespace wecopt::cli {

struct OptionWalk {
  std::function<void(const std::string& word)> positional;
  std::function<void(const std::string& option, const std::string& value)> value;
  // Optional: offered every option first; takes it (and, by moving i, its
  // value) and answers true, or leaves it to the allowed list.
  std::function<bool(const std::string& option, int& i)> special;
};

// Returns whether --help or -h was given. Throws CommandError for an
// option the command does not take (naming those it does) and for one
// whose value is missing.
bool walk_options(int argc, char** argv, const std::set<std::string>& allowed, const OptionWalk& walk);

// An option's value as an integer or a finite number in [lo, hi]; throws
// CommandError naming the option, the range and what was given.
int integer_value(const std::string& option, const std::string& text, int lo, int hi);
double number_value(const std::string& option, const std::string& text, double lo, double hi);

}  // namespace wecopt::cli
