// run_case writes a valid result set, and a checkpoint resumes a run.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "test_helpers.hpp"
#include "wecopt/solver/error.hpp"
#include "wecopt/solver/results_file.hpp"
#include "wecopt/solver/run.hpp"

using namespace wecopt;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wecopt_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(RunCase, WritesResultsSummaryAndXdmf) {
  auto j = still_tank_json(0.02, 0.4, 0.2, 0.1);
  j["write_snapshots"] = true;
  j["output_interval"] = 0.05;
  const auto dir = fresh_dir("results");
  RunOptions o;
  o.out_dir = dir.string();
  const auto summary = run_case(parse_case(j), o);
  EXPECT_EQ(summary["status"], "succeeded");
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "results.xdmf"));
  EXPECT_FALSE(fs::exists(dir / "checkpoint.bin"));
  const auto times = read_snapshot_times((dir / "results.h5").string());
  ASSERT_EQ(times.size(), 3u);  // t = 0, 0.05, 0.1
  const auto snap = read_snapshot((dir / "results.h5").string(), 2);
  EXPECT_EQ(snap.x.size(), summary["particles"]["total"].get<std::size_t>());
  const auto series = read_all_series((dir / "results.h5").string());
  ASSERT_TRUE(series.count("bottom"));
  const auto& t = series.at("bottom").at("time");
  EXPECT_GE(t.size(), 10u);
  EXPECT_EQ(series.at("bottom").at("p").size(), t.size());
  fs::remove_all(dir);
}

TEST(RunCase, CancelLeavesCheckpointAndResumeFinishes) {
  auto j = still_tank_json(0.02, 0.4, 0.2, 0.2);
  const Case c = parse_case(j);
  const auto dir = fresh_dir("resume");
  std::atomic<bool> cancel{false};
  RunOptions o;
  o.out_dir = dir.string();
  o.cancel = &cancel;
  o.progress_interval = 0;
  o.on_progress = [&](const Progress& p) {
    if (p.time > 0.08) cancel = true;
  };
  EXPECT_THROW(run_case(c, o), Cancelled);
  ASSERT_TRUE(fs::exists(dir / "checkpoint.bin"));
  const auto before = read_all_series((dir / "results.h5").string()).at("bottom").at("time");
  ASSERT_FALSE(before.empty());
  EXPECT_LT(before.back(), 0.2);

  cancel = false;
  o.on_progress = nullptr;
  const auto summary = run_case(c, o);
  EXPECT_EQ(summary["status"], "succeeded");
  EXPECT_TRUE(summary["resumed"].get<bool>());
  const auto after = read_all_series((dir / "results.h5").string()).at("bottom").at("time");
  // One continuous record: strictly increasing, from 0 to the end.
  EXPECT_DOUBLE_EQ(after.front(), 0.0);
  EXPECT_GE(after.back(), 0.2 - 0.011);
  for (std::size_t k = 1; k < after.size(); ++k) ASSERT_GT(after[k], after[k - 1]);
  fs::remove_all(dir);
}
