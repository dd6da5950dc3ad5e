// wecopt submit STUDY.json --server URL [--token T] [--key K]
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "study_options.hpp"
#include "study_table.hpp"

namespace wecopt::cli {
namespace {

const char* submit_usage =
    "usage: wecopt submit STUDY.json --server URL [--token T] [--key K]\n\n"
    "Sends a study to a running `wecopt serve` and prints its id and state.\n\n"
    "  --server URL  e.g. http://127.0.0.1:8080\n"
    "  --token T     bearer token (default: $WECOPT_TOKEN)\n"
    "  --key K       Idempotency-Key: submitting again with the same key returns the same study\n";

}  // namespace

int submit_main(int argc, char** argv) {
  try {
    const StudyOptions o = parse_study_options(argc, argv, {"--server", "--token", "--key"});
    if (o.help) return std::fputs(submit_usage, stdout), 0;
    if (o.positional.size() != 1 || o.source.server.empty()) return std::fputs(submit_usage, stderr), 2;
    const nlohmann::json body = read_json_file(o.positional[0]);
    const nlohmann::json study = api_request_with_key(o.source, "/studies", body, o.idempotency_key);
    std::cout << study_status_line(study) << "\n";
    return 0;
  } catch (const CommandError& e) {
    std::fprintf(stderr, "wecopt submit: %s\n", e.what());
    return 2;
  }
}

}  // namespace wecopt::cli
