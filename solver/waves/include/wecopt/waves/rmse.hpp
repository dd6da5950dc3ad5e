#pragma once
// Root-mean-square error between a numerical and an expected record,
// (5.8) and (6.20).
#include <functional>
#include <vector>

#include "wecopt/waves/uniform_record.hpp"

namespace wecopt::waves {

double rmse(const std::vector<double>& numerical, const std::vector<double>& expected);
// Against a theoretical record evaluated at the record's own sample times.
double rmse(const UniformRecord& numerical, const std::function<double(double)>& expected);

}  // namespace wecopt::waves
