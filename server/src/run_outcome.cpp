#include "wecopt/server/run_outcome.hpp"

#include <algorithm>

#include "wecopt/db/sha256.hpp"

namespace wecopt::server {
namespace {

void flatten(const nlohmann::json& j, const std::string& prefix, std::map<std::string, double>& out) {
  if (j.is_number()) {
    out[prefix] = j.get<double>();
  } else if (j.is_boolean()) {
    out[prefix] = j.get<bool>() ? 1.0 : 0.0;
  } else if (j.is_object()) {
    for (const auto& [k, v] : j.items()) flatten(v, prefix.empty() ? k : prefix + "." + k, out);
  }
}

}  // namespace

std::map<std::string, double> flatten_figures(const nlohmann::json& figures) {
  std::map<std::string, double> out;
  flatten(figures, "", out);
  return out;
}

std::vector<db::Artifact> collect_artifacts(const std::filesystem::path& data_dir,
                                            const std::filesystem::path& case_dir) {
  namespace fs = std::filesystem;
  std::vector<db::Artifact> out;
  for (const auto& e : fs::directory_iterator(case_dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    // Restart points and half-written temporaries are not results.
    if (name.rfind("checkpoint", 0) == 0 || name.ends_with(".tmp")) continue;
    out.push_back({name, fs::relative(e.path(), data_dir).generic_string(),
                   static_cast<std::int64_t>(e.file_size()), db::sha256_file(e.path().string())});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

}  // namespace wecopt::server
