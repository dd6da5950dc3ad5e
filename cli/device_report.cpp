#include "device_report.hpp"

#include <cmath>
#include <cstdio>

#include "wecopt/devices/device_figures.hpp"

namespace wecopt::cli {

namespace {

double number_or_nan(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

void print_window(const nlohmann::json& figures) {
  const auto& w = figures["window"];
  std::printf("  window [%.3f, ", w["start"].get<double>());
  if (w["end"].is_number()) std::printf("%.3f] s", w["end"].get<double>());
  else std::printf("end] s");
  if (figures.contains("analysed_seconds")) std::printf(", %.3f s analysed", number_or_nan(figures, "analysed_seconds"));
  std::printf("\n");
}

// " Rc/H = ..., <equation>: <prediction> (ratio ...)" of one comparison.
void print_against_table_4_1(const nlohmann::json& comparison) {
  std::printf(" Rc/H = %.4g, %s: %.4g (ratio %.3g)\n", number_or_nan(comparison, "relative_freeboard"),
              comparison.value("predicted_by", std::string("no prediction")).c_str(),
              number_or_nan(comparison, "predicted_dimensionless_rate"), number_or_nan(comparison, "ratio_to_prediction"));
}

}  // namespace

nlohmann::json device_report(const std::string& dir, const nlohmann::json& summary_figures,
                             std::optional<double> start, std::optional<double> until) {
  std::optional<devices::AnalysisWindow> window;
  if (start || until) {
    // The other end stays as the case set it (every device monitor of a
    // case has the same window).
    devices::AnalysisWindow asked;
    for (const auto& [name, f] : summary_figures.items())
      if (f.is_object() && f.contains("inputs") && f["inputs"].is_object() && f["inputs"].contains("window_start"))
        asked = devices::window_from_inputs(f["inputs"]);
    // The period stays too, so the figures keep their standard errors.
    window = devices::AnalysisWindow{start.value_or(asked.start), until.value_or(asked.end), asked.period};
  }
  return devices::device_figures(dir, window);
}

void add_overtopping_at_incident_height(nlohmann::json& analysis) {
  if (!analysis.contains("devices") || !analysis["devices"].contains(devices::overtopping_monitor_name)) return;
  if (!analysis.contains("reflection")) return;
  const auto& r = analysis["reflection"];
  const double Hi = number_or_nan(r, "incident_height_m");
  if (!(Hi > 0)) return;
  // The mean level at the same two gauges over the same window: a flume
  // whose water sank (or rose) offered the wave another freeboard.
  double level = 0;
  int found = 0;
  for (const auto& x : r["gauge_x"])
    for (const auto& [name, g] : analysis["gauges"].items())
      if (g.contains("x") && g["x"] == x && g.contains("record")) level += number_or_nan(g["record"], "mean_elevation_m"), ++found;
  const double shift = found == 2 && std::isfinite(level) ? level / 2 : 0.0;
  auto& o = analysis["devices"][devices::overtopping_monitor_name];
  o["at_incident_height"] = devices::overtopping_at_wave_height(o, Hi);
  o["at_incident_height"]["wave_height_from"] = "Goda & Suzuki incident height between the gauges at x = " +
                                                r["gauge_x"][0].dump() + " and " + r["gauge_x"][1].dump() + " m";
  if (found == 2) {
    o["at_incident_height_and_level"] = devices::overtopping_at_wave_height(o, Hi, shift);
    o["at_incident_height_and_level"]["level_from"] = "mean elevation at the same two gauges over the same window";
  }
}

void print_device_report(const nlohmann::json& d) {
  if (d.contains(devices::owc_chamber_monitor_name)) {
    const auto& c = d[devices::owc_chamber_monitor_name];
    std::printf("OWC chamber (chapter 5):\n");
    print_window(c);
    std::printf("  EEI (5.7)                     %10.4f %%\n", number_or_nan(c, "EEI"));
    std::printf("  mean pneumatic power (5.2)    %10.4g W/m\n", number_or_nan(c, "mean_pneumatic_power_w_per_m"));
    std::printf("  incident power P_i (5.6)      %10.4g W/m\n", number_or_nan(c, "incident_power_w_per_m"));
    std::printf("  rms eta, v, p_air             %10.4g m, %.4g m/s, %.4g Pa\n", number_or_nan(c, "eta_rms_m"),
                number_or_nan(c, "v_rms_m_per_s"), number_or_nan(c, "p_air_rms_pa"));
  }
  if (d.contains(devices::owc_vorticity_monitor_name)) {
    const auto& v = d[devices::owc_vorticity_monitor_name];
    std::printf("OWC vorticity region (omega* = omega sqrt(lambda/g)):\n");
    print_window(v);
    std::printf("  time mean of the mean |omega*| %9.4f (over %.0f particles on average)\n",
                number_or_nan(v, "time_mean_abs_omega_star"), number_or_nan(v, "time_mean_particles"));
    if (v.contains("time_mean_sum_abs_omega_star"))
      std::printf("  time mean of sum |omega*|      %9.4g; area integral %.4g m^2\n",
                  number_or_nan(v, "time_mean_sum_abs_omega_star"),
                  number_or_nan(v, "time_mean_area_integral_abs_omega_star_m2"));
  }
  if (d.contains(devices::overtopping_monitor_name)) {
    const auto& o = d[devices::overtopping_monitor_name];
    std::printf("Overtopping (chapter 4), cot alpha = %.4g, Rc/H = %.4g:\n", number_or_nan(o, "cot_alpha"),
                number_or_nan(o, "relative_freeboard"));
    print_window(o);
    std::printf("  q                             %10.4g m^2/s (reservoir at the end %.4g m^2)\n",
                number_or_nan(o, "mean_rate_m2_per_s"), number_or_nan(o, "final_volume_m2"));
    std::printf("  q / sqrt(g H^3)               %10.4g; %s: %.4g (ratio %.3g)\n", number_or_nan(o, "dimensionless_rate"),
                o.value("predicted_by", std::string("no prediction")).c_str(),
                number_or_nan(o, "predicted_dimensionless_rate"), number_or_nan(o, "ratio_to_prediction"));
    if (o.contains("at_incident_height")) {
      const auto& i = o["at_incident_height"];
      std::printf("  at the incident H = %.4g m:   %10.4g;", number_or_nan(i, "wave_height_m"),
                  number_or_nan(i, "dimensionless_rate"));
      print_against_table_4_1(i);
    }
    if (o.contains("at_incident_height_and_level")) {
      const auto& i = o["at_incident_height_and_level"];
      std::printf("  and the level it had (%+.4f m): Rc = %.4g m,", number_or_nan(i, "still_water_shift_m"),
                  number_or_nan(i, "crest_freeboard_m"));
      print_against_table_4_1(i);
    }
  }
}

}  // namespace wecopt::cli
