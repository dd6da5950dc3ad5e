// wecopt status [ID] (--server URL | --db FILE)
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "study_options.hpp"
#include "study_table.hpp"
#include "wecopt/db/store.hpp"
#include "wecopt/server/json_views.hpp"
#include "wecopt/solver/run.hpp"

namespace wecopt::cli {
namespace {

const char* status_usage =
    "usage: wecopt status [ID] [--server URL [--token T] | --db FILE]\n\n"
    "Without ID: the latest studies, one line each. With ID: the study, its case\n"
    "counts, its best design and its running cases. Reads a service (--server) or a\n"
    "local database (--db, default wecopt.db).\n";

nlohmann::json latest_studies(const StudySource& src) {
  if (!src.server.empty()) return api_request(src, "GET", "/studies?limit=50")["studies"];
  if (!std::filesystem::exists(src.db_path)) throw CommandError("no database " + src.db_path + " (--db FILE)");
  db::Store store(src.db_path, solver_version(), 1);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& s : store.list_studies({}).studies) list.push_back(server::study_json(s));
  return list;
}

}  // namespace

int status_main(int argc, char** argv) {
  try {
    const StudyOptions o = parse_study_options(argc, argv, {"--server", "--token", "--db"});
    if (o.help) return std::fputs(status_usage, stdout), 0;
    if (o.positional.size() > 1) return std::fputs(status_usage, stderr), 2;
    if (o.positional.empty()) {
      for (const auto& s : latest_studies(o.source)) std::cout << study_status_line(s) << "\n";
      return 0;
    }
    const nlohmann::json s = fetch_study(o.source, parse_study_id(o.positional[0]));
    std::cout << study_status_line(s) << "\n";
    for (const auto& c : s["cases"])
      if (c["state"] == "running")
        std::printf("  case %lld running %.1f%%  %s\n", c["id"].get<long long>(),
                    100 * c["progress"].get<double>(), c["name"].get<std::string>().c_str());
    if (s.contains("error")) std::cout << "  error: " << s["error"].get<std::string>() << "\n";
    return 0;
  } catch (const CommandError& e) {
    std::fprintf(stderr, "wecopt status: %s\n", e.what());
    return 2;
  }
}

}  // namespace wecopt::cli
