#include <gtest/gtest.h>

#include "validate/report.hpp"

namespace wv = wecopt::validation;

namespace {

wv::Report two_rows(wv::Verdict second) {
  wv::Report r;
  r.tier = "quick", r.scheme = "thesis", r.solver_version = "0.1+abc", r.catalogue = "catalogue.json";
  wv::RowResult a;
  a.name = "still_tank", a.title = "Still tank";
  wv::CheckResult k;
  k.name = "level drift", k.unit = "dx", k.band = "|x| <= 0.2 dx", k.reason = "issue 27";
  k.reference = {0.0, "a still tank keeps its level"};
  k.value = 0.05, k.verdict = wv::Verdict::met;
  a.checks.push_back(k);
  a.cases.push_back({"still_tank.quick", "succeeded", 20.0, 4.0, 1500, false, std::nullopt, ""});
  wv::RowResult b;
  b.name = "point_absorber", b.title = "Point absorber";
  wv::CheckResult p;
  p.name = "mean power | b = 240", p.unit = "W/m", p.band = "within 5 % of the reference";
  p.reference = {8.31, "experiment"};
  p.beside.push_back({7.92, "thesis SPH"});
  p.value = 8.45, p.difference_percent = 1.68, p.verdict = second;
  b.checks.push_back(p);
  r.rows = {a, b};
  return r;
}

}  // namespace

TEST(ValidationReport, ExitCodeIsOneExactlyWhenABandIsMissed) {
  EXPECT_EQ(wv::exit_code(two_rows(wv::Verdict::met)), 0);
  EXPECT_EQ(wv::exit_code(two_rows(wv::Verdict::reported)), 0);
  EXPECT_EQ(wv::exit_code(two_rows(wv::Verdict::not_run)), 0);
  EXPECT_EQ(wv::exit_code(two_rows(wv::Verdict::missed)), 1);
}

TEST(ValidationReport, JsonHoldsEveryCheckAndTheCounts) {
  const auto j = wv::report_json(two_rows(wv::Verdict::missed));
  EXPECT_EQ(j["verdicts"]["met"], 1);
  EXPECT_EQ(j["verdicts"]["missed"], 1);
  EXPECT_FALSE(j["all_met"].get<bool>());
  const auto& p = j["rows"][1]["checks"][0];
  EXPECT_EQ(p["verdict"], "missed");
  EXPECT_DOUBLE_EQ(p["reference"]["value"].get<double>(), 8.31);
  EXPECT_EQ(p["beside"][0]["source"], "thesis SPH");
  EXPECT_DOUBLE_EQ(j["rows"][0]["cases"][0]["wall_seconds_per_simulated_second"].get<double>(), 5.0);
}

TEST(ValidationReport, MarkdownTableHasOneLinePerCheckAndNoStrayPipes) {
  const std::string md = wv::report_markdown(two_rows(wv::Verdict::met));
  EXPECT_NE(md.find("| still_tank | level drift | 0 dx (a still tank keeps its level) | \\|x\\| <= 0.2 dx | 0.05 dx |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("8.45 W/m (+1.68 %)"), std::string::npos) << md;
  EXPECT_NE(md.find("8.31 W/m (experiment); 7.92 W/m (thesis SPH)"), std::string::npos) << md;
  EXPECT_NE(md.find("mean power \\| b = 240"), std::string::npos) << md;  // a bare pipe would split the row
  EXPECT_NE(md.find("still_tank.quick: 5 s/s"), std::string::npos) << md;
  EXPECT_NE(md.find("2 met, 0 missed"), std::string::npos) << md;
}

TEST(ValidationReport, CostsAgainstABaselineReportByCaseName) {
  wv::Report r = two_rows(wv::Verdict::met);
  nlohmann::json baseline = wv::report_json(two_rows(wv::Verdict::met));
  baseline["rows"][0]["cases"][0]["wall_seconds_per_simulated_second"] = 2.5;
  wv::add_baseline(r, baseline);
  ASSERT_TRUE(r.rows[0].cases[0].baseline_per_simulated_second);
  EXPECT_DOUBLE_EQ(*r.rows[0].cases[0].baseline_per_simulated_second, 2.5);
  EXPECT_NE(wv::report_markdown(r).find("still_tank.quick: 5 s/s, x2.00 of the baseline"), std::string::npos);
  EXPECT_DOUBLE_EQ(wv::report_json(r)["rows"][0]["cases"][0]["baseline_wall_seconds_per_simulated_second"].get<double>(), 2.5);
}

TEST(ValidationReport, CasesAnOlderAcceptedSolverComputedAreNamed) {
  wv::Report r = two_rows(wv::Verdict::met);
  EXPECT_EQ(wv::report_markdown(r).find("computed by solver"), std::string::npos);
  r.rows[0].cases[0].solver_version = "0.1.0+1823662878d5";
  const std::string md = wv::report_markdown(r);
  EXPECT_NE(md.find("1 case was computed by solver 0.1.0+1823662878d5 (accepted for this one)."), std::string::npos) << md;
  EXPECT_EQ(wv::report_json(r)["rows"][0]["cases"][0]["solver_version"], "0.1.0+1823662878d5");
}
