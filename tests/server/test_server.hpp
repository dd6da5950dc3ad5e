#pragma once
// What the server tests share: a temporary folder, small real cases, the
// service started in-process on a free loopback port, and polling.
#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "wecopt/server/service.hpp"

namespace wecopt::server::test {

class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("wecopt-server-test-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A still tank, 0.2 m x 0.1 m of water at dx = 0.01 m: about 200 fluid
// particles, so a run of `end_time` seconds of simulated time is quick.
inline nlohmann::json tiny_case(double end_time = 0.05, const std::string& name = "tiny") {
  return {{"name", name},
          {"dx", 0.01},
          {"end_time", end_time},
          {"output_interval", end_time / 5},
          {"sample_interval", end_time / 50},
          {"tank", {{"length", 0.2}, {"height", 0.15}}},
          {"fluid_regions", {{{"rectangle", {{"min", {0.0, 0.0}}, {"max", {0.2, 0.1}}}}}}},
          {"gauges", {{{"name", "mid"}, {"kind", "elevation"}, {"x", 0.1}}}}};
}

inline nlohmann::json study_of(const std::string& name, std::vector<nlohmann::json> cases) {
  return {{"name", name}, {"cases", cases}};
}

inline bool wait_until(const std::function<bool()>& done, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return done();
}

inline nlohmann::json body_of(const httplib::Result& r) {
  if (!r || r->body.empty()) return nullptr;
  return nlohmann::json::parse(r->body, nullptr, false);
}

// The service on a free loopback port, with its store and data in `dir`.
class RunningService {
 public:
  explicit RunningService(const std::filesystem::path& dir, int workers = 2,
                          std::function<void(ServiceOptions&)> adjust = {}) {
    ServiceOptions o;
    o.db_path = (dir / "test.db").string();
    o.data_dir = (dir / "data").string();
    o.web_dir = (dir / "web").string();
    o.port = 0;
    o.workers = workers;
    o.threads_per_case = 1;
    o.checkpoint_interval = 0.5;
    if (adjust) adjust(o);
    service_ = std::make_unique<Service>(o);
    port_ = service_->start();
  }
  int port() const { return port_; }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(30, 0);
    return c;
  }
  void stop() { service_->stop(); }

 private:
  std::unique_ptr<Service> service_;
  int port_ = 0;
};

// Submits a study and returns its id (fails the test on anything but 201).
inline std::int64_t submit(httplib::Client& c, const nlohmann::json& study) {
  auto r = c.Post("/api/v1/studies", study.dump(), "application/json");
  if (!r || r->status != 201) return -1;
  return body_of(r)["id"].get<std::int64_t>();
}

inline nlohmann::json get_json(httplib::Client& c, const std::string& path) {
  return body_of(c.Get(path.c_str()));
}

inline bool study_finished(httplib::Client& c, std::int64_t id) {
  const auto s = get_json(c, "/api/v1/studies/" + std::to_string(id));
  if (!s.is_object() || !s.contains("state")) return false;
  const auto state = s["state"].get<std::string>();
  return state == "succeeded" || state == "failed" || state == "cancelled";
}

}  // namespace wecopt::server::test
