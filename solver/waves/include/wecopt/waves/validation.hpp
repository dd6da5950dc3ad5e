#pragma once
// Argument checks shared by the wave functions: each throws
// std::invalid_argument naming the field and the allowed range.
#include <string>

namespace wecopt::waves {

void require_positive(const std::string& field, double value);
void require_non_negative(const std::string& field, double value);
void require_in_range(const std::string& field, double value, double low, double high);

}  // namespace wecopt::waves
