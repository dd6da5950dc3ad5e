#include "nlopt_algorithms.hpp"

namespace wecopt::opt {

// Constraint support as documented in the NLopt manual ("NLopt Algorithms"):
// of the derivative-free algorithms only COBYLA, ISRES, the original DIRECT
// implementations and AUGLAG (around any local algorithm) take inequality
// constraints.
const std::vector<NloptAlgorithmInfo>& nlopt_algorithms() {
  static const std::vector<NloptAlgorithmInfo> table = {
      {"LN_BOBYQA", NLOPT_LN_BOBYQA, false, false, false},
      {"LN_COBYLA", NLOPT_LN_COBYLA, false, true, false},
      {"LN_SBPLX", NLOPT_LN_SBPLX, false, false, false},
      {"LN_NELDERMEAD", NLOPT_LN_NELDERMEAD, false, false, false},
      {"LN_PRAXIS", NLOPT_LN_PRAXIS, false, false, false},
      {"LN_NEWUOA_BOUND", NLOPT_LN_NEWUOA_BOUND, false, false, false},
      {"GN_DIRECT", NLOPT_GN_DIRECT, true, false, false},
      {"GN_DIRECT_L", NLOPT_GN_DIRECT_L, true, false, false},
      {"GN_DIRECT_L_RAND", NLOPT_GN_DIRECT_L_RAND, true, false, false},
      {"GN_ORIG_DIRECT", NLOPT_GN_ORIG_DIRECT, true, true, false},
      {"GN_ORIG_DIRECT_L", NLOPT_GN_ORIG_DIRECT_L, true, true, false},
      {"GN_CRS2_LM", NLOPT_GN_CRS2_LM, true, false, false},
      {"GN_ISRES", NLOPT_GN_ISRES, true, true, false},
      {"GN_ESCH", NLOPT_GN_ESCH, true, false, false},
      {"GN_MLSL_LDS", NLOPT_G_MLSL_LDS, true, false, true},
      {"AUGLAG", NLOPT_AUGLAG, false, true, true},
  };
  return table;
}

std::optional<NloptAlgorithmInfo> find_nlopt_algorithm(const std::string& name) {
  for (const auto& a : nlopt_algorithms())
    if (name == a.name) return a;
  return std::nullopt;
}

std::vector<std::string> nlopt_algorithm_names() {
  std::vector<std::string> out;
  for (const auto& a : nlopt_algorithms()) out.emplace_back(a.name);
  return out;
}

std::vector<std::string> nlopt_local_algorithm_names() {
  std::vector<std::string> out;
  for (const auto& a : nlopt_algorithms())
    if (!a.global && !a.needs_local) out.emplace_back(a.name);
  return out;
}

std::vector<std::string> nlopt_constrained_algorithm_names() {
  std::vector<std::string> out;
  for (const auto& a : nlopt_algorithms())
    if (a.inequality_constraints) out.emplace_back(a.name);
  return out;
}

}  // namespace wecopt::opt
