// `wecopt validate --seeds N` and `--baseline`: a row judged on the mean of
// its seeds with their spread, and a difference from another report called
// real only beyond twice the standard error of the two ensembles' means.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "validate/ensemble.hpp"
#include "validate/report.hpp"
#include "validate/row_evaluation.hpp"

namespace wv = wecopt::validation;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

wv::CaseRun owc_run(const std::string& name, double eei, bool failed = false) {
  const fs::path dir = fs::temp_directory_path() / ("wecopt_ensemble_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << json{{"particles", {{"fluid", 1000}, {"lost", 0}, {"total", 1200}}},
                                              {"figures", {{"owc", {{"EEI", eei}}}}}}
                                             .dump();
  wv::CaseRun r;
  r.variant = "owc", r.case_name = name, r.state = failed ? "failed" : "succeeded", r.dir = dir;
  if (failed) r.error = "unstable at 3.0 s";
  r.wall_seconds = 10, r.end_time = 2;
  return r;
}

wv::Row owc_row() {
  wv::Row row;
  row.name = "owc", row.title = "OWC";
  wv::Variant v;
  v.name = "owc";
  v.tiers[wv::Tier::quick] = {0.5, 2.0};
  row.variants = {v};
  wv::Check k;
  k.name = "EEI", k.unit = "%";
  k.figure = {{"kind", "summary"}, {"pointer", "/figures/owc/EEI"}};
  k.reference.value = 0.1, k.reference.source = "thesis";
  k.bands[wv::Tier::quick] = wv::parse_band({{"within_percent", 5}, {"reason", "test"}}, "/band");
  row.checks = {k};
  return row;
}

}  // namespace

TEST(ValidationEnsemble, SeedStatisticsAreTheMeanAndTheSampleStandardDeviation) {
  const auto s = wv::seed_statistics({0.100, 0.104, 0.096});
  EXPECT_NEAR(s.mean, 0.1, 1e-15);
  ASSERT_TRUE(s.sd);
  EXPECT_NEAR(*s.sd, 0.004, 1e-12);
  EXPECT_EQ(s.count, 3);
  EXPECT_FALSE(wv::seed_statistics({0.1}).sd);
}

TEST(ValidationEnsemble, ADifferenceIsRealOnlyBeyondTwiceTheStandardErrorOfTheMeans) {
  // 5 seeds each with sd 0.01: the SE of the difference is 0.01 sqrt(2/5) = 0.00632.
  wv::SeedStatistics a{1.0, 0.01, 5}, near{1.012, 0.01, 5}, far{1.014, 0.01, 5}, single{1.1, std::nullopt, 1};
  EXPECT_EQ(wv::separation(a, near), wv::Separation::within_spread);
  EXPECT_EQ(wv::separation(a, far), wv::Separation::beyond_spread);
  EXPECT_EQ(wv::separation(a, single), wv::Separation::no_spread);
}

TEST(ValidationEnsemble, ARowOverSeedsIsJudgedOnTheMeanAndCarriesTheSpreadAndEveryCost) {
  wv::RunFiles s0(owc_run("owc.quick", 0.100)), s1(owc_run("owc.quick.seed1", 0.104)), s2(owc_run("owc.quick.seed2", 0.096));
  std::vector<wv::RunsByVariant> seeds = {{{"owc", &s0}}, {{"owc", &s1}}, {{"owc", &s2}}};
  const wv::RowResult r = wv::evaluate_row(owc_row(), wv::Tier::quick, seeds);
  ASSERT_EQ(r.checks.size(), 1u);
  const auto& k = r.checks[0];
  ASSERT_TRUE(k.value);
  EXPECT_NEAR(*k.value, 0.1, 1e-15);
  ASSERT_EQ(k.seed_values.size(), 3u);
  EXPECT_NEAR(*k.seed_sd, 0.004, 1e-12);
  EXPECT_EQ(k.verdict, wv::Verdict::met);
  EXPECT_EQ(r.cases.size(), 3u);

  // One seed alone is 4 % off and meets the 5 % band; the ensemble is what is judged.
  wv::RunFiles f1(owc_run("owc.quick.seed1", 0.3, true)), g1(owc_run("owc.quick.seed1", 0.120));
  std::vector<wv::RunsByVariant> with_failure = {{{"owc", &s0}}, {{"owc", &f1}}, {{"owc", &s2}}};
  const auto failed = wv::evaluate_row(owc_row(), wv::Tier::quick, with_failure).checks[0];
  EXPECT_EQ(failed.verdict, wv::Verdict::missed) << "a seed that gave no figure misses the band";
  EXPECT_NE(failed.note.find("seed 1: "), std::string::npos) << failed.note;
  EXPECT_NE(failed.note.find("unstable at 3.0 s"), std::string::npos) << failed.note;
  std::vector<wv::RunsByVariant> spread = {{{"owc", &s0}}, {{"owc", &g1}}, {{"owc", &s2}}};
  const auto wide = wv::evaluate_row(owc_row(), wv::Tier::quick, spread).checks[0];
  EXPECT_NEAR(*wide.value, 0.316 / 3, 1e-12);
  EXPECT_EQ(wide.verdict, wv::Verdict::missed) << "mean 0.1053 is 5.3 % off";
}

TEST(ValidationEnsemble, AReportBesideItsBaselineSaysWhetherEachDifferenceExceedsTheSpread) {
  auto report_with = [](double mean, double sd) {
    wv::Report r;
    r.tier = "quick", r.scheme = "default", r.seeds = 5, r.perturbation = 1e-6;
    wv::RowResult row;
    row.name = "owc";
    wv::CheckResult k;
    k.name = "EEI", k.unit = "%", k.value = mean, k.seed_sd = sd, k.seed_values = {mean, mean, mean, mean, mean};
    k.verdict = wv::Verdict::reported;
    row.checks = {k};
    row.cases.push_back({"owc.quick", "succeeded", 20.0, 4.0, 1500, false, std::nullopt, ""});
    r.rows = {row};
    return r;
  };
  const json baseline = wv::report_json(report_with(0.100, 0.002));
  EXPECT_DOUBLE_EQ(baseline["rows"][0]["checks"][0]["seeds"]["sd"].get<double>(), 0.002);
  wv::Report same = report_with(0.101, 0.002), other = report_with(0.104, 0.002);
  wv::add_baseline(same, baseline);
  wv::add_baseline(other, baseline);
  ASSERT_TRUE(same.rows[0].checks[0].against_baseline);
  EXPECT_EQ(*same.rows[0].checks[0].against_baseline, wv::Separation::within_spread);
  EXPECT_EQ(*other.rows[0].checks[0].against_baseline, wv::Separation::beyond_spread);
  const std::string md = wv::report_markdown(other);
  EXPECT_NE(md.find("0.104 ± 0.002 % (5 seeds)"), std::string::npos) << md;
  EXPECT_NE(md.find("baseline 0.1 ± 0.002 % (5 seeds): beyond the spread"), std::string::npos) << md;
  EXPECT_EQ(wv::report_json(other)["rows"][0]["checks"][0]["baseline"]["separation"], "beyond the spread");
}
