// Short, coarse wave-tank runs for CI (the thesis' resolutions are in
// docs/validation.md). Each runs the full path: the waves section, the
// paddle as a moving wall, the SPH scheme with its defaults (the thesis'),
// the gauge monitor, the results file and the record analysis.
//
// Bands, fixed before the first run, and why:
// - Dominant frequency within 2 % of the paddle's: linear wavemaker theory
//   makes the wave at the paddle's frequency whatever the resolution. The
//   record holds about 8 periods after the spin-up (12 in all). With 4
//   (8 in all, until session 11) the estimate sat 1-2 % high with an sd
//   of 0.5-0.9 %: over seven runs whose inputs differed by 1e-7, f T
//   ranged 1.0087-1.0214, and two of seven runs that differed only in
//   rounding fell outside the band (docs/performance.md, "Is the spread
//   the float's?"). With 12 periods seven runs of seeds 1-7 of
//   initial_perturbation (1e-6 dx) gave f T 0.9986-1.0052.
// - Regular wave height within [0.6, 1.4] of the target: 4 particles per
//   wave height loses height to numerical dissipation over the travel to
//   the gauge, the thesis measures +20-25 % at its fine resolution
//   (Table 3.1), and the beach just past the gauge reflects part of the
//   wave back onto it.
// - JONSWAP peak frequency within 20 % of fp: the Welch resolution over the
//   short record is 1/8 Hz, 12.5 % of fp, and a 30-component sea over a
//   few peak periods is one noisy realisation. Hm0 within [0.5, 1.5] of
//   the sea's: the same dissipation and reflection as above, at 3
//   particles per Hm0.
// - The energy window's potential part (3.2) within [0.5, 1.5] of
//   rho g <eta^2> / 2 at the gauge at its centre (session 14): the window
//   spans a wavelength over which the coarse wave changes height.
#include <unistd.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

#include "tank_case.hpp"
#include "wecopt/solver/case.hpp"
#include "wecopt/solver/results_file.hpp"
#include "wecopt/solver/run.hpp"
#include "wecopt/solver/wave_tank.hpp"
#include "wecopt/waves/dispersion.hpp"
#include "wecopt/waves/elevation_analysis.hpp"

using namespace wecopt;

namespace {

struct GaugeRecord {
  std::vector<double> t, eta;
  std::map<std::string, std::map<std::string, std::vector<double>>> series;  // every monitor's
};

GaugeRecord run_tank(const nlohmann::json& j, const std::string& dir_name) {
  register_wave_tank();
  const Case c = parse_case(j);
  const auto dir = std::filesystem::temp_directory_path() / (dir_name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  RunOptions o;
  o.out_dir = dir.string();
  o.threads = 1;
  o.checkpoint_interval = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const auto summary = run_case(c, o);
  std::printf("%s: %ld steps, %.1f s wall\n", dir_name.c_str(), summary["steps"].get<long>(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const auto series = read_all_series((dir / "results.h5").string());
  std::filesystem::remove_all(dir);
  return {series.at("gauge").at("time"), series.at("gauge").at("eta"), series};
}

}  // namespace

// The same regular-wave run under either c0 rule (issue 10), same bands.
void check_regular_wave(const std::string& c0_rule) {
  const double height = 0.05, period = 0.6;
  TankShape s;
  s.end_time = 12 * period;
  auto j = flap_tank_json(s, {{"regular", {{"height", height}, {"period", period}}},
                              // 4 per height: coarse on purpose, to fit CI (the default 8 is for studies)
                              {"min_particles_per_height", 4},
                              {"energy_windows", {{{"name", "energy"}, {"x", 0.5}}}}});
  j["numerics"]["c0_rule"] = c0_rule;
  const auto r = run_tank(j, "wecopt_tank_regular_" + c0_rule);
  const auto wave = waves::RegularWave::from_period(height, period, s.depth);
  waves::AnalysisOptions o;
  // Arrival at the gauge at the group velocity, plus two periods for the ramp.
  o.spin_up_end = 0.5 / waves::group_velocity(wave.wave_number, s.depth) + 2 * period;
  o.min_frequency = 0.5 / period;
  const auto a = waves::analyze_elevation(r.t, r.eta, o);
  const double f = a["dominant_frequency_hz"], h = a["zero_upcrossing"]["mean_height_m"];
  std::printf("dominant %.4f Hz (paddle %.4f), mean height %.4f m (target %.4f), %d waves\n", f, 1 / period, h,
              height, a["zero_upcrossing"]["waves"].get<int>());
  EXPECT_NEAR(f * period, 1.0, 0.02);
  EXPECT_GT(h / height, 0.6);
  EXPECT_LT(h / height, 1.4);

  // The energy window (3.2) about the gauge, over the same whole periods:
  // its potential part against rho g <eta^2> / 2 at the gauge. The window
  // spans a wavelength around the gauge and the wave changes along it, so
  // the band is wide; (3.2) summed per particle read -40 J/m^2 against 3 in
  // a tank like this one (docs/waves.md).
  const auto& e = r.series.at("energy");
  const double from = o.spin_up_end, to = from + std::floor((r.t.back() - from) / period) * period;
  double potential = 0, eta2 = 0, eta_mean = 0;
  int n = 0, m = 0;
  for (std::size_t i = 0; i < e.at("time").size(); ++i)
    if (e.at("time")[i] >= from && e.at("time")[i] < to) potential += e.at("potential")[i], ++n;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] >= from && r.t[i] < to) eta_mean += r.eta[i], ++m;
  eta_mean /= m;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] >= from && r.t[i] < to) eta2 += (r.eta[i] - eta_mean) * (r.eta[i] - eta_mean);
  ASSERT_GT(n, 0);
  const double gauge_potential = 0.5 * 1000 * 9.81 * eta2 / m;
  std::printf("energy window: potential %.4f J/m^2 against %.4f from the gauge\n", potential / n, gauge_potential);
  EXPECT_GT(potential / n / gauge_potential, 0.5);
  EXPECT_LT(potential / n / gauge_potential, 1.5);
}

TEST(TankRun, RegularWaveHasThePaddleFrequencyAndAboutTheTargetHeight) { check_regular_wave("group_velocity"); }

// In this deep tank (d = 0.25 m, kd = 2.8) 25 c_g = 11.7 m/s is below
// 10 sqrt(g d) = 15.7 m/s: the flow-speed rule is the stiffer one here
// (the orbital speed, 0.26 m/s, does not decide), and the wave must come
// out within the same bands.
TEST(TankRun, RegularWaveUnderTheFlowSpeedC0Rule) { check_regular_wave("flow_speed"); }

TEST(TankRun, JonswapSeaPeaksAtItsPeakFrequency) {
  const double fp = 1.0, hm0 = 0.06;
  TankShape s;
  s.dx = 0.02;
  s.end_time = 10;
  auto j = piston_tank_json(s, {{"irregular",
                                 {{"peak_frequency", fp}, {"band", {0.6, 2.0}}, {"components", 30}, {"seed", 3},
                                  {"hm0", hm0}}},
                                {"min_particles_per_height", 2}});
  const auto r = run_tank(j, "wecopt_tank_jonswap");
  waves::AnalysisOptions o;
  o.spin_up_end = 2.0;  // the peak's arrival at 0.5 m (c_g about 0.7 m/s) and the ramp
  o.welch_segment_duration = 8.0;
  const auto a = waves::analyze_elevation(r.t, r.eta, o);
  const double peak = a["peak_frequency_hz"], h = a["hm0_m"];
  std::printf("peak %.3f Hz (fp %.3f), Hm0 %.4f m (target %.4f)\n", peak, fp, h, hm0);
  EXPECT_NEAR(peak / fp, 1.0, 0.2);
  EXPECT_GT(h / hm0, 0.5);
  EXPECT_LT(h / hm0, 1.5);
}
