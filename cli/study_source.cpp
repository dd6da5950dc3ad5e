#include "study_source.hpp"

#include <httplib.h>

#include <filesystem>
#include <fstream>

#include "wecopt/db/store.hpp"
#include "wecopt/server/json_views.hpp"
#include "wecopt/solver/run.hpp"

namespace wecopt::cli {

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CommandError("cannot read " + path);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw CommandError(path + " is not JSON: " + e.what());
  }
}

namespace {

nlohmann::json request(const StudySource& src, const std::string& method, const std::string& path,
                       const nlohmann::json& body, const std::string& key) {
  httplib::Client client(src.server);
  if (!client.is_valid()) throw CommandError("--server " + src.server + " is not an http:// URL");
  client.set_read_timeout(60, 0);
  httplib::Headers headers;
  if (!src.token.empty()) headers.emplace("Authorization", "Bearer " + src.token);
  if (!key.empty()) headers.emplace("Idempotency-Key", key);
  const std::string url = "/api/v1" + path;
  httplib::Result r = method == "POST" ? client.Post(url, headers, body.dump(), "application/json")
                                       : client.Get(url, headers);
  if (!r) throw CommandError("cannot reach " + src.server + ": " + httplib::to_string(r.error()));
  const nlohmann::json answer = nlohmann::json::parse(r->body, nullptr, false);
  if (r->status >= 400) {
    std::string msg = src.server + " answered " + std::to_string(r->status);
    if (answer.is_object() && answer.contains("error")) msg += ": " + answer["error"].get<std::string>();
    if (answer.is_object() && answer.contains("errors"))
      for (const auto& e : answer["errors"])
        msg += "\n  " + e.value("field", std::string()) + ": " + e.value("message", std::string());
    throw CommandError(msg);
  }
  return answer;
}

}  // namespace

nlohmann::json api_request(const StudySource& src, const std::string& method,
                           const std::string& path, const nlohmann::json& body) {
  return request(src, method, path, body, "");
}

nlohmann::json api_request_with_key(const StudySource& src, const std::string& path,
                                    const nlohmann::json& body, const std::string& key) {
  return request(src, "POST", path, body, key);
}

nlohmann::json fetch_study(const StudySource& src, std::int64_t id) {
  if (!src.server.empty()) return api_request(src, "GET", "/studies/" + std::to_string(id));
  if (!std::filesystem::exists(src.db_path)) throw CommandError("no database " + src.db_path + " (--db FILE)");
  db::Store store(src.db_path, solver_version(), 1);
  auto s = store.study(id);
  if (!s || s->deleted_at) throw CommandError("study " + std::to_string(id) + " is not in " + src.db_path);
  nlohmann::json j = server::study_detail_json(*s);
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : store.list_cases(id, {}).cases) cases.push_back(server::case_summary_json(c));
  j["cases"] = cases;
  return j;
}

std::int64_t parse_study_id(const std::string& text) {
  try {
    std::size_t used = 0;
    const long long id = std::stoll(text, &used);
    if (used == text.size() && id > 0) return id;
  } catch (const std::exception&) {
  }
  throw CommandError("a study id is a positive integer (got \"" + text + "\")");
}

}  // namespace wecopt::cli
