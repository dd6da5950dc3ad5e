// A bounded concurrent load on loopback: no error, no lost study.
#include <gtest/gtest.h>

#include <atomic>
#include <set>

#include "test_server.hpp"

namespace wecopt::server {
using namespace test;

TEST(Load, TwoHundredConcurrentRequestsLoseNothing) {
  TempDir dir;
  RunningService server(dir.path(), 1);
  constexpr int clients = 8, rounds = 10;  // 8 x 10 x 3 = 240 requests
  std::atomic<int> failures{0};
  std::mutex ids_mutex;
  std::set<std::int64_t> ids;
  std::vector<std::thread> threads;
  const auto t0 = std::chrono::steady_clock::now();
  for (int t = 0; t < clients; ++t)
    threads.emplace_back([&, t] {
      auto c = server.client();
      for (int i = 0; i < rounds; ++i) {
        const std::string key = "load-" + std::to_string(t) + "-" + std::to_string(i);
        auto post = c.Post("/api/v1/studies", {{"Idempotency-Key", key}},
                           study_of(key, {tiny_case()}).dump(), "application/json");
        if (!post || post->status != 201) {
          ++failures;
          continue;
        }
        const auto id = body_of(post)["id"].get<std::int64_t>();
        {
          std::lock_guard lock(ids_mutex);
          ids.insert(id);
        }
        auto one = c.Get(("/api/v1/studies/" + std::to_string(id)).c_str());
        auto list = c.Get("/api/v1/studies?limit=20");
        if (!one || one->status != 200 || !list || list->status != 200) ++failures;
      }
    });
  for (auto& th : threads) th.join();
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[ measured ] " << clients * rounds * 3 << " requests from " << clients
            << " clients in " << took << " s\n";
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(clients * rounds));
  auto c = server.client();
  auto all = get_json(c, "/api/v1/studies?limit=1000");
  EXPECT_EQ(all["total"], clients * rounds);
  std::set<std::int64_t> listed;
  for (const auto& s : all["studies"]) listed.insert(s["id"].get<std::int64_t>());
  EXPECT_EQ(listed, ids);
  // One distinct case: run once, every other study answered by the cache.
  ASSERT_TRUE(wait_until([&] { return get_json(c, "/api/v1/health")["cases"]["succeeded"] == clients * rounds; }, 60));
}

}  // namespace wecopt::server
