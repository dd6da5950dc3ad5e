#pragma once
// Where the study commands read studies from: a running service (--server
// URL, with --token or WECOPT_TOKEN) or a local database (--db FILE).
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace wecopt::cli {

// A failed request or a refused study; what() is the message to print.
class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StudySource {
  std::string server;  // e.g. http://127.0.0.1:8080
  std::string token;
  std::string db_path = "wecopt.db";
};

// Reads a JSON file; throws CommandError naming the file.
nlohmann::json read_json_file(const std::string& path);

// The API under /api/v1 of a service. Throws CommandError with the
// service's error and every field it names.
nlohmann::json api_request(const StudySource& src, const std::string& method,
                           const std::string& path, const nlohmann::json& body = nullptr);

// POST with an Idempotency-Key header.
nlohmann::json api_request_with_key(const StudySource& src, const std::string& path,
                                    const nlohmann::json& body, const std::string& key);

// A study as GET /studies/{id} shows it, from the service or the database.
nlohmann::json fetch_study(const StudySource& src, std::int64_t id);

std::int64_t parse_study_id(const std::string& text);  // throws CommandError

}  // namespace wecopt::cli
