#include "wecopt/solver/run.hpp"

const char* wecopt_version_string() { return wecopt::solver_version(); }
