#include "wecopt/waves/validation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace wecopt::waves {

namespace {
[[noreturn]] void fail(const std::string& field, double value, const std::string& allowed) {
  std::ostringstream msg;
  msg << field << " = " << value << " is out of range: must be " << allowed;
  throw std::invalid_argument(msg.str());
}
}  // namespace

void require_positive(const std::string& field, double value) {
  if (!(value > 0) || std::isnan(value)) fail(field, value, "> 0");
}

void require_non_negative(const std::string& field, double value) {
  if (!(value >= 0) || !std::isfinite(value)) fail(field, value, ">= 0 and finite");
}

void require_in_range(const std::string& field, double value, double low, double high) {
  if (!(value >= low && value <= high)) {
    std::ostringstream allowed;
    allowed << "in [" << low << ", " << high << "]";
    fail(field, value, allowed.str());
  }
}

}  // namespace wecopt::waves
