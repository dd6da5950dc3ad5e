#pragma once
// The derivative-free NLopt algorithms a study may name, with what each
// needs and supports. One table, read by the study parser (to refuse what
// cannot work, with the reason) and by the NLopt driver.
#include <optional>
#include <string>
#include <vector>

#include <nlopt.h>

namespace wecopt::opt {

struct NloptAlgorithmInfo {
  const char* name;
  nlopt_algorithm id;
  bool global;              // needs finite bounds, searches the whole box
  bool inequality_constraints;
  bool needs_local;         // a subsidiary local algorithm (AUGLAG, MLSL)
};

const std::vector<NloptAlgorithmInfo>& nlopt_algorithms();
std::optional<NloptAlgorithmInfo> find_nlopt_algorithm(const std::string& name);
std::vector<std::string> nlopt_algorithm_names();
// The local algorithms allowed under AUGLAG or MLSL.
std::vector<std::string> nlopt_local_algorithm_names();
// Names of the algorithms that accept inequality constraints.
std::vector<std::string> nlopt_constrained_algorithm_names();

}  // namespace wecopt::opt
