#include "wecopt/waves/rmse.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace wecopt::waves {

double rmse(const std::vector<double>& numerical, const std::vector<double>& expected) {
  if (numerical.size() != expected.size() || numerical.empty()) {
    throw std::invalid_argument("RMSE: numerical record has " + std::to_string(numerical.size()) +
                                " samples, expected " + std::to_string(expected.size()) +
                                "; they must be as many, and at least one");
  }
  double sum = 0;
  for (std::size_t i = 0; i < numerical.size(); ++i) {
    const double e = numerical[i] - expected[i];
    sum += e * e;
  }
  return std::sqrt(sum / numerical.size());  // (5.8), (6.20)
}

double rmse(const UniformRecord& numerical, const std::function<double(double)>& expected) {
  std::vector<double> theory(numerical.values.size());
  for (std::size_t i = 0; i < theory.size(); ++i) theory[i] = expected(numerical.time(i));
  return rmse(numerical.values, theory);
}

}  // namespace wecopt::waves
