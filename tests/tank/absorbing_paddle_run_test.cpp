// A flap facing a vertical wall one wavelength away: a closed tank at
// resonance (L = 2 x lambda / 2), so every wave the flap reflects back adds
// to the standing wave. An absorbing flap takes the wall's reflection in,
// and the standing wave stays that of one incident and one reflected wave.
//
// Bands, fixed before the first run, and why:
// - The tank of the CI regular wave (d = 0.25 m, T = 0.6 s, kd = 2.8, H =
//   0.05 m, dx = 0.0125 m), closed at L = lambda = 0.56 m. The wall's
//   reflection returns to the paddle at 2 L / c_g = 2.4 s and the paddle's
//   re-reflection reaches the wall again at 3.6 s; over [4, 6] s
//   the reflecting flap's standing wave carries the incident,
//   the wall's and the re-reflected waves (about 4 a at the antinode), the
//   absorbing flap's only two (2 a). Its peak-to-peak must be below 0.8 of
//   the reflecting flap's: at 4 particles per wave height the waves lose
//   height on the way, which narrows the contrast, and the controller's
//   gain is tuned to the wave's frequency only.
// - Measured at L / 2, an antinode of the standing wave. (A first version
//   measured 0.06 m from the end wall, inside the wall's kernel support and
//   0.1 lambda off the antinode, where the two runs differed by 0.82 only;
//   the mid-tank antinode is where a standing wave is read.)
// - The absorbing run's peak-to-peak at L / 2 within [0.5, 1.4] x 2 H:
//   the standing wave of the incident wave and its full reflection, less
//   the dissipation at this resolution (the CI regular wave keeps about
//   0.76 of its height over a similar path).
#include <unistd.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "tank_case.hpp"
#include "wecopt/solver/case.hpp"
#include "wecopt/solver/results_file.hpp"
#include "wecopt/solver/run.hpp"
#include "wecopt/solver/wave_tank.hpp"
#include "wecopt/waves/dispersion.hpp"

using namespace wecopt;

namespace {

constexpr double depth = 0.25, period = 0.6, height = 0.05, dx = 0.0125;

double antinode_peak_to_peak(bool absorbing) {
  const auto wave = waves::RegularWave::from_period(height, period, depth);
  const double length = wave.wavelength();
  nlohmann::json waves_section = {{"regular", {{"height", height}, {"period", period}}},
                                  {"min_particles_per_height", 4}};
  if (absorbing) waves_section["active_absorption"] = nlohmann::json::object();
  TankShape shape;
  shape.dx = dx, shape.depth = depth, shape.end_time = 6.0;
  // The CI tank with its beach replaced by a vertical wall at x = L.
  auto j = flap_tank_json(shape, waves_section);
  const double top = j["walls"][0]["polygon"][2][1];
  j["name"] = absorbing ? "absorbing_flap" : "reflecting_flap";
  j["walls"][1] = {{"name", "bottom_and_end_wall"},
                   {"polyline", {{-8 * dx, 0}, {length, 0}, {length, top}}},
                   {"solid_side", "right"}};
  j["fluid_regions"] = {{{"polygon", {{0, 0}, {length, 0}, {length, depth}, {0, depth}}}}};
  j["gauges"] = {{{"name", "antinode"}, {"kind", "elevation"}, {"x", length / 2}}};
  register_wave_tank();
  const Case c = parse_case(j);
  const auto dir = std::filesystem::temp_directory_path() /
                   ((absorbing ? "wecopt_absorbing_" : "wecopt_reflecting_") + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  RunOptions o;
  o.out_dir = dir.string();
  o.threads = 1;
  o.checkpoint_interval = 0;
  run_case(c, o);
  const auto series = read_all_series((dir / "results.h5").string());
  std::filesystem::remove_all(dir);
  const auto& t = series.at("antinode").at("time");
  const auto& eta = series.at("antinode").at("eta");
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 4.0) lo = std::min(lo, eta[i]), hi = std::max(hi, eta[i]);
  if (absorbing) EXPECT_TRUE(series.at("paddle").count("absorption_displacement"));
  return hi - lo;
}

}  // namespace

TEST(AbsorbingPaddle, TakesInTheWavesAReflectingWallSendsBack) {
  const double reflecting = antinode_peak_to_peak(false), absorbing = antinode_peak_to_peak(true);
  std::printf("peak-to-peak at L / 2 over [4, 6] s: reflecting flap %.4f m, absorbing flap %.4f m (2 H = %.3f)\n",
              reflecting, absorbing, 2 * height);
  EXPECT_LT(absorbing, 0.8 * reflecting);
  EXPECT_GT(absorbing / (2 * height), 0.5);
  EXPECT_LT(absorbing / (2 * height), 1.4);
}
