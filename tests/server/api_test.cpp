// The API end to end on a real server: submit, poll, results, series,
// snapshots, the cache, idempotency, cancel, delete and polling by stamp.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "test_server.hpp"
#include "wecopt/server/api.hpp"

namespace wecopt::server {
using namespace test;

class Api : public ::testing::Test {
 protected:
  TempDir dir;
  RunningService server{dir.path()};
  httplib::Client c = server.client();
};

TEST_F(Api, HealthAnswersWithTheSolverVersion) {
  auto h = get_json(c, "/api/v1/health");
  EXPECT_EQ(h["status"], "ok");
  EXPECT_FALSE(h["solver_version"].get<std::string>().empty());
  EXPECT_EQ(h["workers"], 2);
}

TEST_F(Api, OpenApiDocumentListsExactlyTheRoutesTheServerAnswers) {
  auto doc = get_json(c, "/api/v1/openapi.json");
  ASSERT_TRUE(doc.contains("paths"));
  std::size_t operations = 0;
  for (const auto& [path, methods] : doc["paths"].items()) operations += methods.size();
  const auto routes = api_routes();
  EXPECT_EQ(operations, routes.size() + 1);  // + openapi.json itself
  for (const Route& r : routes) {
    std::string method = r.method;
    std::transform(method.begin(), method.end(), method.begin(), ::tolower);
    EXPECT_TRUE(doc["paths"][r.path].contains(method)) << r.method << " " << r.path;
    // Every documented route is routed: an unknown id is the handler's 404
    // ("... does not exist"), never the server's "no endpoint".
    const std::string path = std::regex_replace(
        std::regex_replace(std::string(api_prefix) + r.path, std::regex(R"(\{id\})"), "999999"),
        std::regex(R"(\{[a-z_]+\})"), "x");
    httplib::Result res = r.method == "GET"    ? c.Get(path.c_str())
                          : r.method == "POST" ? c.Post(path.c_str(), "{}", "application/json")
                                               : c.Delete(path.c_str());
    ASSERT_TRUE(res) << path;
    EXPECT_NE(std::find(r.statuses.begin(), r.statuses.end(), res->status), r.statuses.end())
        << r.method << " " << path << " answered " << res->status << " (not documented)";
    EXPECT_EQ(res->body.find("no endpoint"), std::string::npos) << path;
  }
  auto unknown = c.Get("/api/v1/nothing-here");
  EXPECT_EQ(unknown->status, 404);
  EXPECT_NE(unknown->body.find("no endpoint"), std::string::npos);
}

TEST_F(Api, SubmitPollToCompletionAndReadResultsSeriesAndSnapshots) {
  const auto id = submit(c, study_of("one", {tiny_case()}));
  ASSERT_GT(id, 0);
  ASSERT_TRUE(wait_until([&] { return study_finished(c, id); }, 60));
  auto study = get_json(c, "/api/v1/studies/" + std::to_string(id));
  ASSERT_EQ(study["state"], "succeeded") << study.dump(2);
  EXPECT_DOUBLE_EQ(study["progress"].get<double>(), 1.0);
  const auto case_id = study["cases"][0]["id"].get<std::int64_t>();
  const std::string base = "/api/v1/cases/" + std::to_string(case_id);

  auto kase = get_json(c, base);
  EXPECT_EQ(kase["state"], "succeeded");
  EXPECT_EQ(kase["attempts"], 1);
  EXPECT_EQ(kase["case"]["dx"], 0.01);
  bool has_h5 = false;
  for (const auto& a : kase["artifacts"]) {
    EXPECT_EQ(a["sha256"].get<std::string>().size(), 64u);
    if (a["name"] == "results.h5") {
      has_h5 = true;
      const auto on_disk = dir.path() / "data" / "cases" / std::to_string(case_id) / "results.h5";
      EXPECT_EQ(a["size"].get<std::int64_t>(), static_cast<std::int64_t>(std::filesystem::file_size(on_disk)));
    }
  }
  EXPECT_TRUE(has_h5) << kase["artifacts"].dump();

  auto series = get_json(c, base + "/series");
  ASSERT_FALSE(series["series"].empty()) << series.dump();
  const auto first = series["series"][0];
  const auto samples = first["samples"].get<std::size_t>();
  EXPECT_GE(samples, 40u);  // sample_interval = end_time / 50
  auto whole = get_json(c, base + "/series/" + first["name"].get<std::string>());
  EXPECT_EQ(whole["values"].size(), samples);
  EXPECT_EQ(whole["time"].size(), samples);
  auto thin = get_json(c, base + "/series/" + first["name"].get<std::string>() + "?max_points=10");
  EXPECT_LE(thin["values"].size(), 10u);
  EXPECT_EQ(thin["samples"], samples);
  EXPECT_EQ(c.Get((base + "/series/mid/no_such_series").c_str())->status, 404);

  auto snaps = get_json(c, base + "/snapshots");
  ASSERT_GE(snaps["snapshots"].size(), 2u) << snaps.dump();
  auto snap = get_json(c, base + "/snapshot?time=0.03&fields=u,p");
  ASSERT_TRUE(snap.is_object());
  EXPECT_NEAR(snap["time"].get<double>(), 0.03, 0.011);  // output interval 0.01 s
  const auto n = snap["count"].get<std::size_t>();
  EXPECT_GT(n, 100u);
  for (const char* f : {"x", "z", "kind", "u", "p"}) EXPECT_EQ(snap["fields"][f].size(), n) << f;
  EXPECT_FALSE(snap["fields"].contains("rho"));

  auto file = c.Get((base + "/artifacts/summary.json").c_str());
  ASSERT_EQ(file->status, 200);
  EXPECT_EQ(nlohmann::json::parse(file->body)["status"], "succeeded");
}

TEST_F(Api, CacheAnswersARepeatedCaseWithoutRunningIt) {
  const auto first = submit(c, study_of("first", {tiny_case()}));
  ASSERT_TRUE(wait_until([&] { return study_finished(c, first); }, 60));
  const auto first_case = get_json(c, "/api/v1/studies/" + std::to_string(first))["cases"][0];
  ASSERT_EQ(first_case["state"], "succeeded");
  // The same case, its end time off in the 12th digit: one case after rounding.
  auto again = tiny_case(0.05 + 1e-12);
  auto r = c.Post("/api/v1/studies", study_of("again", {again}).dump(), "application/json");
  ASSERT_EQ(r->status, 201);
  auto body = body_of(r);
  EXPECT_EQ(body["state"], "succeeded");  // answered in the POST itself
  auto cached = get_json(c, "/api/v1/studies/" + body["id"].dump())["cases"][0];
  EXPECT_EQ(cached["cached_from"], first_case["id"]);
  EXPECT_EQ(cached["attempts"], 0);
  EXPECT_EQ(cached["results"], first_case["results"]);
}

TEST_F(Api, IdempotencyKeyMakesARetriedSubmissionReturnTheFirstStudy) {
  const std::string body = study_of("retried", {tiny_case()}).dump();
  httplib::Headers key{{"Idempotency-Key", "submit-7f3a"}};
  auto first = c.Post("/api/v1/studies", key, body, "application/json");
  auto second = c.Post("/api/v1/studies", key, body, "application/json");
  ASSERT_EQ(first->status, 201);
  ASSERT_EQ(second->status, 200);
  EXPECT_EQ(second->get_header_value("Idempotent-Replayed"), "true");
  EXPECT_EQ(body_of(first)["id"], body_of(second)["id"]);
  EXPECT_EQ(get_json(c, "/api/v1/studies")["total"], 1);
  auto other = c.Post("/api/v1/studies", key, study_of("different", {tiny_case()}).dump(),
                      "application/json");
  EXPECT_EQ(other->status, 422);
  EXPECT_EQ(body_of(other)["errors"][0]["field"], "Idempotency-Key");
}

TEST_F(Api, CancelStopsARunningCaseWithinTwoSeconds) {
  const auto id = submit(c, study_of("long", {tiny_case(200.0, "long")}));
  const std::string study = "/api/v1/studies/" + std::to_string(id);
  ASSERT_TRUE(wait_until([&] {
    auto s = get_json(c, study);
    return s["cases"][0]["state"] == "running" && s["cases"][0]["sim_time"].get<double>() > 0;
  }, 30));
  const auto t0 = std::chrono::steady_clock::now();
  auto r = c.Post((study + "/cancel").c_str(), "", "application/json");
  ASSERT_EQ(r->status, 200);
  ASSERT_TRUE(wait_until([&] { return get_json(c, study)["cases"][0]["state"] == "cancelled"; }, 5));
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[ measured ] cancel took " << took << " s\n";
  EXPECT_LT(took, 2.0);
  EXPECT_EQ(get_json(c, study)["state"], "cancelled");
}

TEST_F(Api, DeleteIsIdempotentAndTheStudyIsGone) {
  const auto id = submit(c, study_of("doomed", {tiny_case(200.0, "doomed")}));
  const std::string path = "/api/v1/studies/" + std::to_string(id);
  EXPECT_EQ(c.Delete(path.c_str())->status, 204);
  EXPECT_EQ(c.Delete(path.c_str())->status, 204);
  EXPECT_EQ(c.Get(path.c_str())->status, 404);
  EXPECT_EQ(c.Delete("/api/v1/studies/999999")->status, 404);
  EXPECT_EQ(get_json(c, "/api/v1/studies")["total"], 0);
}

TEST_F(Api, UpdatedAfterReturnsOnlyWhatChanged) {
  submit(c, study_of("a", {tiny_case(200.0, "slow")}));
  auto list = get_json(c, "/api/v1/studies");
  const auto cursor = list["cursor"].get<std::int64_t>();
  const auto b = submit(c, study_of("b", {tiny_case(0.05, "b")}));
  c.Post("/api/v1/studies/1/cancel", "", "application/json");
  ASSERT_TRUE(wait_until([&] { return study_finished(c, 1) && study_finished(c, b); }, 60));
  auto changed = get_json(c, "/api/v1/studies?updated_after=" + std::to_string(cursor));
  EXPECT_EQ(changed["studies"].size(), 2u);
  const auto later = changed["cursor"].get<std::int64_t>();
  EXPECT_GT(later, cursor);
  auto none = get_json(c, "/api/v1/studies?updated_after=" + std::to_string(later));
  EXPECT_TRUE(none["studies"].empty()) << none.dump();
}

TEST_F(Api, ListingPages) {
  for (int i = 0; i < 5; ++i) submit(c, study_of("p" + std::to_string(i), {tiny_case(200.0)}));
  auto page = get_json(c, "/api/v1/studies?limit=2&offset=2");
  EXPECT_EQ(page["total"], 5);
  ASSERT_EQ(page["studies"].size(), 2u);
  EXPECT_EQ(page["studies"][0]["name"], "p2");
  EXPECT_EQ(page["next_offset"], 4);
  for (int i = 1; i <= 5; ++i)
    c.Post(("/api/v1/studies/" + std::to_string(i) + "/cancel").c_str(), "", "application/json");
}

}  // namespace wecopt::server
