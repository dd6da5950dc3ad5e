#include "study_options.hpp"

#include "option_walk.hpp"

#include "wecopt/server/options.hpp"

namespace wecopt::cli {

StudyOptions parse_study_options(int argc, char** argv, const std::set<std::string>& allowed) {
  StudyOptions o;
  if (const char* t = std::getenv("WECOPT_TOKEN")) o.source.token = t;
  OptionWalk walk;
  walk.positional = [&](const std::string& w) { o.positional.push_back(w); };
  walk.special = [&](const std::string& a, int& i) {
    if (!allowed.count("--executor") || (a != "--executor" && a.rfind("--slurm-", 0) != 0)) return false;
    if (i + 1 >= argc) throw CommandError(a + " needs a value");
    try {
      if (!server::read_executor_option(a, argv[i + 1], o.executor)) return false;
    } catch (const server::UsageError& e) {
      throw CommandError(e.what());
    }
    ++i;
    return true;
  };
  walk.value = [&](const std::string& a, const std::string& v) {
    if (a == "--server") o.source.server = v;
    else if (a == "--token") o.source.token = v;
    else if (a == "--db") o.source.db_path = v;
    else if (a == "--data") o.data_dir = v;
    else if (a == "--workers") o.workers = integer_value(a, v, 1, 256);
    else if (a == "--threads-per-case") o.threads_per_case = integer_value(a, v, 1, 256);
    else if (a == "--key") o.idempotency_key = v;
    else if (a == "--out") o.out = v;
    else if (a == "--accept-solver") {
      if (v.empty()) throw CommandError("--accept-solver needs a solver version, as `wecopt --version` prints it");
      o.accepted_solver_versions.push_back(v);
    }
    else if (a == "--checkpoint-interval") {
      try {
        std::size_t used = 0;
        o.checkpoint_interval = std::stod(v, &used);
        if (used != v.size() || !(o.checkpoint_interval >= 0.1 && o.checkpoint_interval <= 86400))
          throw std::invalid_argument(v);
      } catch (const std::exception&) {
        throw CommandError("--checkpoint-interval must be a number of seconds in [0.1, 86400] (got \"" +
                           v + "\")");
      }
    }
    else if (a == "--format") {
      if (v != "table" && v != "csv" && v != "json")
        throw CommandError("--format must be table, csv or json (got \"" + v + "\")");
      o.format = v;
    }
  };
  o.help = walk_options(argc, argv, allowed, walk);
  return o;
}

}  // namespace wecopt::cli
