// wecopt results ID [--format table|csv|json] (--server URL | --db FILE)
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "study_options.hpp"
#include "study_table.hpp"

namespace wecopt::cli {
namespace {

const char* results_usage =
    "usage: wecopt results ID [--format table|csv|json] [--server URL [--token T] | --db FILE]\n\n"
    "Every evaluation of a study with its variables and figures (every case, for a\n"
    "named list of cases), the best design, and for grids the main effect of each\n"
    "variable. json is what GET /api/v1/studies/ID answers.\n";

}  // namespace

int results_main(int argc, char** argv) {
  try {
    const StudyOptions o = parse_study_options(argc, argv, {"--server", "--token", "--db", "--format"});
    if (o.help) return std::fputs(results_usage, stdout), 0;
    if (o.positional.size() != 1) return std::fputs(results_usage, stderr), 2;
    write_study_results(std::cout, fetch_study(o.source, parse_study_id(o.positional[0])), o.format);
    return 0;
  } catch (const CommandError& e) {
    std::fprintf(stderr, "wecopt results: %s\n", e.what());
    return 2;
  }
}

}  // namespace wecopt::cli
