// A short coarse overtopping run through run_case, and the same flume with
// the paddle still as the control.
//
// Case: the chapter 4 flume shortened so the waves reach the ramp sooner
// (slope from 1.5 m to 4.5 m, flume 8 m), d = 0.82 m, dx = d/15, ramp at
// 45 degrees, crest 0.12 m wide (2 dx is 0.109 m), Rc = 0.2 H, piston
// paddle for H = 0.1 m, T = 0.8 s, 15 s, window [9, 15] s (the wave
// front travels the 4.5 m at c_g = 0.63 m/s in about 7.2 s).
//
// Band and why: q / sqrt(g H^3) in [0.003, 1]. Table 4.1 gives 0.103 (4.3)
// at 45 degrees. At d/15 the 0.1 m wave is under 2 particles high and loses
// height on its way (a smaller wave overtops much less: q goes as H^1.5
// exp(-k Rc/H)), hence a factor ~30 below; the factor 10 above leaves room
// for splashing at a crest only 0.37 dx above still water. With the
// paddle still, what crosses the crest is the start-up transient alone: it
// must be under a tenth of the rate with waves.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "device_cases.hpp"
#include "wecopt/devices/device_figures.hpp"
#include "wecopt/solver/results_file.hpp"
#include "wecopt/solver/run.hpp"
#include "wecopt/waves/dispersion.hpp"
#include "wecopt/waves/paddle_transfer.hpp"

using namespace wecopt;

namespace {
nlohmann::json run_flume(bool waves_on, const std::string& name) {
  const double H = 0.1, T = 0.8, d = 0.82;
  const auto wave = waves::RegularWave::from_period(H, T, d);
  const double stroke = waves_on ? H / waves::piston_stroke_ratio(wave.kd()) : 0.0;
  nlohmann::json device = {{"alpha", 45}, {"crest_width", 0.12}, {"slope_start_x", 1.5}, {"slope_end_x", 4.5}, {"flume_length", 8.0},
                           {"analysis", {{"start", 9.0}}}};
  if (waves_on)
    device["paddle"] = {{"motion", {{"type", "translation"}, {"amplitude", {stroke / 2, 0}}, {"period", T}}}};
  auto j = overtopping_case_json(d / 15, device, 15.0);
  j["sample_interval"] = 0.02;
  const std::string dir = (std::filesystem::temp_directory_path() / name).string();
  std::filesystem::remove_all(dir);
  RunOptions o;
  o.out_dir = dir;
  o.threads = 1;
  o.checkpoint_interval = 0;
  auto summary = run_case(parse_device_case(j), o);
  summary["dir"] = dir;
  return summary;
}
}  // namespace

TEST(OvertoppingRun, CoarseShortFlumeRateIsInBandAndAboveTheStillControl) {
  const auto waves = run_flume(true, "wecopt_overtopping_run_test");
  ASSERT_EQ(waves["status"], "succeeded");
  const auto& f = waves["figures"]["overtopping"];
  std::printf("q = %.4g m^2/s, q/sqrt(gH^3) = %.4g, Table 4.1 (%s) %.4g, ratio %.3g, reservoir %.4g m^2, wall %.1f s\n",
              f["mean_rate_m2_per_s"].get<double>(), f["dimensionless_rate"].get<double>(),
              f["predicted_by"].get<std::string>().c_str(), f["predicted_dimensionless_rate"].get<double>(),
              f["ratio_to_prediction"].get<double>(), f["final_volume_m2"].get<double>(),
              waves["wall_seconds"].get<double>());
  EXPECT_EQ(f["predicted_by"], "Table 4.1, Eq. 4.3");
  EXPECT_NEAR(f["predicted_dimensionless_rate"].get<double>(), 0.10316373, 1e-8);
  EXPECT_GE(f["dimensionless_rate"].get<double>(), 0.003);
  EXPECT_LE(f["dimensionless_rate"].get<double>(), 1.0);

  // The reservoir starts empty and what falls in stays there.
  const auto series = read_all_series(waves["dir"].get<std::string>() + "/results.h5");
  const auto& volume = series.at("overtopping").at("volume");
  EXPECT_EQ(volume.front(), 0.0);
  double peak = 0;
  for (double v : volume) {
    EXPECT_GE(v, peak - 2 * std::pow(0.82 / 15, 2));  // at most two particles splash back
    peak = std::max(peak, v);
  }
  const auto again = devices::device_figures(waves["dir"].get<std::string>());
  EXPECT_NEAR(again["overtopping"]["dimensionless_rate"].get<double>(), f["dimensionless_rate"].get<double>(), 1e-12);

  const auto still = run_flume(false, "wecopt_overtopping_still_test");
  ASSERT_EQ(still["status"], "succeeded");
  const double q_still = still["figures"]["overtopping"]["mean_rate_m2_per_s"].get<double>();
  std::printf("still paddle: q = %.4g m^2/s\n", q_still);
  EXPECT_LT(q_still, 0.1 * f["mean_rate_m2_per_s"].get<double>());
}
