// Request latency of the list and snapshot endpoints with 1,000 stored
// cases (the numbers in docs/service.md come from this test's output).
#include <gtest/gtest.h>

#include <algorithm>

#include "test_server.hpp"

namespace wecopt::server {
using namespace test;

namespace {

// 1 m x 0.4 m of water at dx = 5 mm: 16,000 fluid particles per snapshot.
nlohmann::json snapshot_case() {
  return {{"name", "tank16k"},
          {"dx", 0.005},
          {"end_time", 0.002},
          {"output_interval", 0.002},
          {"tank", {{"length", 1.0}, {"height", 0.6}}},
          {"fluid_regions", {{{"rectangle", {{"min", {0.0, 0.0}}, {"max", {1.0, 0.4}}}}}}}};
}

struct Timing {
  double p50_ms, p95_ms, max_ms;
  std::size_t bytes;
};

Timing measure(httplib::Client& c, const std::string& path, int n) {
  std::vector<double> ms;
  std::size_t bytes = 0;
  for (int i = 0; i < n; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    auto r = c.Get(path.c_str());
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    EXPECT_TRUE(r && r->status == 200) << path;
    if (r) bytes = r->body.size();
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms[ms.size() * 95 / 100], ms.back(), bytes};
}

}  // namespace

TEST(Latency, ListAndSnapshotWithAThousandStoredCases) {
  TempDir dir;
  RunningService server(dir.path(), 1);
  auto c = server.client();
  const auto first = submit(c, study_of("source", {snapshot_case()}));
  ASSERT_TRUE(wait_until([&] { return study_finished(c, first); }, 120));
  // 1,000 more cases, answered from the first one's result.
  std::vector<nlohmann::json> cases(1000, snapshot_case());
  const auto big = submit(c, study_of("thousand", cases));
  ASSERT_GT(big, 0);
  for (int i = 0; i < 30; ++i) submit(c, study_of("filler" + std::to_string(i), {snapshot_case()}));
  auto health = get_json(c, "/api/v1/health");
  ASSERT_GE(health["cases"]["succeeded"].get<int>(), 1001) << health.dump();
  const auto case_id = get_json(c, "/api/v1/studies/" + std::to_string(big) + "/cases?limit=1")["cases"][0]["id"];

  const std::vector<std::pair<std::string, std::string>> endpoints = {
      {"list studies (50 per page)", "/api/v1/studies?limit=50"},
      {"list cases (100 per page)", "/api/v1/studies/" + std::to_string(big) + "/cases?limit=100"},
      {"study with all 1000 cases", "/api/v1/studies/" + std::to_string(big)},
      {"poll, nothing changed", "/api/v1/studies?updated_after=" + get_json(c, "/api/v1/studies")["cursor"].dump()},
      {"snapshot, all fields", "/api/v1/cases/" + case_id.dump() + "/snapshot"},
      {"snapshot, u only", "/api/v1/cases/" + case_id.dump() + "/snapshot?fields=u"},
  };
  for (const auto& [what, path] : endpoints) {
    const Timing t = measure(c, path, 50);
    std::printf("[ measured ] %-28s p50 %7.2f ms  p95 %7.2f ms  max %7.2f ms  %8zu bytes\n",
                what.c_str(), t.p50_ms, t.p95_ms, t.max_ms, t.bytes);
    // An interactive page needs answers well under a second; this bound
    // catches a quadratic query, not a slow machine.
    EXPECT_LT(t.p95_ms, 1000.0) << what;
  }
}

}  // namespace wecopt::server
