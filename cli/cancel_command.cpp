// wecopt cancel ID (--server URL | --db FILE)
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "study_options.hpp"
#include "study_table.hpp"
#include "wecopt/db/store.hpp"
#include "wecopt/solver/run.hpp"

namespace wecopt::cli {
namespace {

const char* cancel_usage =
    "usage: wecopt cancel ID [--server URL [--token T] | --db FILE]\n\n"
    "Cancels a study: its optimiser stops asking for designs, queued cases never run.\n"
    "With --server, running cases stop within a step. With --db, a `wecopt run` on\n"
    "that database stops asking at once, and lets the cases it is running finish.\n";

}  // namespace

int cancel_main(int argc, char** argv) {
  try {
    const StudyOptions o = parse_study_options(argc, argv, {"--server", "--token", "--db"});
    if (o.help) return std::fputs(cancel_usage, stdout), 0;
    if (o.positional.size() != 1) return std::fputs(cancel_usage, stderr), 2;
    const std::int64_t id = parse_study_id(o.positional[0]);
    if (!o.source.server.empty()) {
      std::cout << study_status_line(api_request(o.source, "POST", "/studies/" + std::to_string(id) + "/cancel"))
                << "\n";
      return 0;
    }
    if (!std::filesystem::exists(o.source.db_path))
      throw CommandError("no database " + o.source.db_path + " (--db FILE)");
    db::Store store(o.source.db_path, solver_version(), 1);
    if (!store.cancel_study(id)) throw CommandError("study " + std::to_string(id) + " is not in " + o.source.db_path);
    std::cout << study_status_line(fetch_study(o.source, id)) << "\n";
    return 0;
  } catch (const CommandError& e) {
    std::fprintf(stderr, "wecopt cancel: %s\n", e.what());
    return 2;
  }
}

}  // namespace wecopt::cli
