// wecopt analyze DIR [--spin-up S] [--until S] [--stop-when RULE]
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "commands.hpp"
#include "device_report.hpp"
#include "stop_when_replay.hpp"
#include "wave_run_analysis.hpp"
#include "wecopt/solver/results_file.hpp"

namespace wecopt::cli {

namespace {

void analyze_usage(FILE* to) {
  std::fprintf(to,
               "usage: wecopt analyze DIR [--spin-up SECONDS] [--until SECONDS] [--stop-when RULE]\n\n"
               "Analyses every wave gauge of a finished wave-tank run in DIR (results.h5 and\n"
               "summary.json from `wecopt sim`): dominant frequency, harmonics, zero-up-crossing\n"
               "height, Hm0, peak frequency, energy density, RMSE against Stokes second order,\n"
               "velocity probes, energy windows (3.2) and the two-gauge reflection coefficient;\n"
               "and a device's figures of merit: the OWC's EEI (5.7), mean pneumatic power (5.2)\n"
               "and mean |omega*| in its region, the overtopping rate q and q/sqrt(gH^3) beside\n"
               "Table 4.1. Prints a table and writes DIR/analysis.json.\n\n"
               "  --spin-up S   discard samples before t = S (default: the wave's arrival at the\n"
               "                farthest gauge at the group velocity, plus 3 periods)\n"
               "  --until S     discard samples after t = S (default: keep to the end)\n"
               "  --stop-when RULE  replays a case's stop_when rule, e.g.\n"
               "                '{\"figure\": \"EEI\", \"relative_se\": 0.02, \"min_periods\": 10}', on this run:\n"
               "                the figure after each whole period of the device's window, where the\n"
               "                rule would have stopped the run, the time that saves and the stopped\n"
               "                figure's distance from the full run's in its SE (OWC, overtopping, bodies)\n"
               "A device's window is the case's \"analysis\" unless --spin-up/--until replace its ends.\n"
               "A part that cannot be computed (e.g. the two-gauge reflection at a spacing near half a\n"
               "wavelength) reads \"not computed: <why>\"; the rest is still reported.\n");
}

double number_or(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

// "not computed: <why>" for a part the analysis could not do, else empty.
std::string why_not(const nlohmann::json& part) {
  return part.contains("not_computed") ? "not computed: " + part["not_computed"].get<std::string>() : "";
}

void print_table(const nlohmann::json& a) {
  const bool regular = a["wave"]["type"] == "regular";
  std::printf("spin-up: %.3f s\n", a["spin_up_s"].get<double>());
  if (regular)
    std::printf("target: H = %.4g m, f = %.4f Hz, wavelength %.4g m, depth %.4g m\n\n", a["wave"]["height"].get<double>(),
                a["wave"]["frequency_hz"].get<double>(), a["wave"]["wavelength"].get<double>(), a["wave"]["depth"].get<double>());
  else
    std::printf("target: JONSWAP fp = %.4f Hz, Hm0 = %.4g m (%d components, seed %llu)\n\n",
                a["wave"]["peak_frequency_hz"].get<double>(), a["wave"]["hm0"].get<double>(), a["wave"]["components"].get<int>(),
                a["wave"]["seed"].get<unsigned long long>());
  if (!a["gauges"].empty())
    std::printf("%-18s %8s %10s %8s %9s %9s %9s %10s %9s\n", "gauge", "x (m)", "f_dom (Hz)", "df (%)", "H_mean (m)",
                "Hm0 (m)", "fp (Hz)", "E (J/m^2)", "RMSE (m)");
  for (const auto& [name, g] : a["gauges"].items()) {
    if (const auto why = why_not(g); !why.empty()) {
      std::printf("%-18s %8.3f  %s\n", name.c_str(), g["x"].get<double>(), why.c_str());
      continue;
    }
    const double df = regular ? g["theory"]["frequency_difference_percent"].get<double>()
                              : g["theory"]["peak_frequency_difference_percent"].get<double>();
    std::printf("%-18s %8.3f %10.4f %8.2f %9.4f %9.4f %9.4f %10.4f %9.4f\n", name.c_str(), g["x"].get<double>(),
                g["dominant_frequency_hz"].get<double>(), df, g["zero_upcrossing"]["mean_height_m"].get<double>(),
                g["hm0_m"].get<double>(), g["peak_frequency_hz"].get<double>(),
                g["energy_density_j_per_m2"].get<double>(), number_or(g, "rmse_m"));
  }
  for (const auto& [name, g] : a["gauges"].items()) {
    if (regular || !g.contains("linear_realisation")) continue;
    const auto& l = g["linear_realisation"];
    std::printf("%s: weighted fp (Young, S^4) %.4f Hz, target's %.4f (%+.2f %%); the paddle's linear sea over the same "
                "window: Hm0 %.4f m, fp %.4f, weighted fp %.4f; SPH against it: Hm0 %+.2f %%, fp %+.2f %%, weighted fp "
                "%+.2f %%, correlation %.3f\n",
                name.c_str(), g["weighted_peak_frequency_hz"].get<double>(),
                g["theory"]["weighted_peak_frequency_hz"].get<double>(),
                g["theory"]["weighted_peak_frequency_difference_percent"].get<double>(), l["hm0_m"].get<double>(),
                l["peak_frequency_hz"].get<double>(), l["weighted_peak_frequency_hz"].get<double>(),
                l["hm0_difference_percent"].get<double>(), l["peak_frequency_difference_percent"].get<double>(),
                l["weighted_peak_frequency_difference_percent"].get<double>(), l["correlation"].get<double>());
  }
  for (const auto& [name, p] : a["velocity_probes"].items())
    if (const auto why = why_not(p); !why.empty())
      std::printf("probe %-12s x = %.3f z = %.3f: %s\n", name.c_str(), p["x"].get<double>(), p["z"].get<double>(),
                  why.c_str());
    else
      std::printf("probe %-12s x = %.3f z = %.3f: RMSE u %.4f m/s, w %.4f m/s\n", name.c_str(), p["x"].get<double>(),
                p["z"].get<double>(), number_or(p, "rmse_u_m_per_s"), number_or(p, "rmse_w_m_per_s"));
  for (const auto& [name, e] : a["energy_windows"].items())
    if (const auto why = why_not(e); !why.empty())
      std::printf("energy %-11s x = %.3f: %s\n", name.c_str(), e["x"].get<double>(), why.c_str());
    else
      std::printf("energy %-11s x = %.3f: E_SPH (3.2) %.4f J/m^2 (kinetic %.4f, potential %.4f); linear theory %.4f\n",
                name.c_str(), e["x"].get<double>(), number_or(e, "energy_density_j_per_m2"), number_or(e, "kinetic_j_per_m2"),
                number_or(e, "potential_j_per_m2"), number_or(e, "theory_j_per_m2"));
  if (a.contains("reflection") && !why_not(a["reflection"]).empty())
    std::printf("reflection (two gauges, spacing %.3f wavelengths): %s\n",
                a["reflection"]["spacing_over_wavelength"].get<double>(), why_not(a["reflection"]).c_str());
  else if (a.contains("reflection"))
    std::printf("reflection (two gauges, spacing %.3f wavelengths): Kr = %.3f, incident %.4f m, reflected %.4f m\n",
                a["reflection"]["spacing_over_wavelength"].get<double>(),
                a["reflection"]["reflection_coefficient"].get<double>(), a["reflection"]["incident_height_m"].get<double>(),
                a["reflection"]["reflected_height_m"].get<double>());
}

}  // namespace

int analyze_main(int argc, char** argv) {
  std::string dir;
  WaveAnalysisOptions options;
  std::optional<StopRule> stop_rule;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    try {
      if (a == "--help" || a == "-h") {
        analyze_usage(stdout);
        return 0;
      } else if ((a == "--spin-up" || a == "--until") && i + 1 < argc) {
        (a == "--spin-up" ? options.spin_up : options.until) = std::stod(argv[++i]);
      } else if (a == "--stop-when" && i + 1 < argc) {
        const std::string text = argv[++i];
        if (!nlohmann::json::accept(text)) {
          std::fprintf(stderr, "wecopt analyze: --stop-when needs a JSON object, e.g. "
                               "'{\"figure\": \"EEI\", \"relative_se\": 0.02}' (got %s)\n", text.c_str());
          return 2;
        }
        try {
          stop_rule = parse_stop_rule(nlohmann::json::parse(text));
        } catch (const CaseError& e) {
          std::fprintf(stderr, "wecopt analyze: --stop-when: %s\n", e.what());
          return 2;
        }
      } else if (!a.empty() && a[0] == '-') {
        std::fprintf(stderr, "wecopt analyze: unknown option %s (or it needs a value)\n", a.c_str());
        analyze_usage(stderr);
        return 2;
      } else if (dir.empty()) dir = a;
      else {
        std::fprintf(stderr, "wecopt analyze: one run directory only (got %s and %s)\n", dir.c_str(), a.c_str());
        return 2;
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "wecopt analyze: %s needs a number of seconds\n", a.c_str());
      return 2;
    }
  }
  if (dir.empty()) {
    analyze_usage(stderr);
    return 2;
  }
  const std::filesystem::path root(dir);
  try {
    std::ifstream in(root / "summary.json");
    if (!in) throw std::runtime_error("cannot open " + (root / "summary.json").string() + ": run `wecopt sim` first");
    nlohmann::json summary;
    in >> summary;
    const auto& figures = summary.at("figures");
    // Each part that fails says why in its place and the others are still
    // reported; only a run with neither a wave nor a device has nothing to give.
    nlohmann::json device;
    try {
      device = device_report(dir, figures, options.spin_up, options.until);
    } catch (const std::exception& e) {
      device = {{"not_computed", e.what()}};
    }
    nlohmann::json analysis = nlohmann::json::object();
    // A device run with no waves section has no wave to analyse; any other run must have one.
    // A body's stop_when replay needs neither.
    if (figures.contains("paddle") || (device.empty() && !stop_rule))
      analysis = analyze_wave_run(read_all_series((root / "results.h5").string()), figures, options);
    if (!device.empty()) analysis["devices"] = device;
    add_overtopping_at_incident_height(analysis);
    std::optional<devices::StopReplay> replay;
    if (stop_rule) {
      replay = devices::replay_stop_rule(dir, *stop_rule);
      analysis["stop_when_replay"] = devices::replay_json(*replay);
    }
    std::ofstream(root / "analysis.json") << analysis.dump(1) << "\n";
    if (analysis.contains("wave")) print_table(analysis);
    if (!device.empty()) {
      std::printf("\n");
      if (const auto why = why_not(device); !why.empty()) std::printf("devices: %s\n", why.c_str());
      else print_device_report(analysis["devices"]);
    }
    if (replay) print_replay(*replay);
    std::printf("\nwritten to %s\n", (root / "analysis.json").string().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wecopt analyze: %s\n", e.what());
    return 1;
  } catch (...) {  // HDF5's exceptions are not std::exceptions
    std::fprintf(stderr, "wecopt analyze: cannot read %s (is the run still writing it?)\n",
                 (root / "results.h5").string().c_str());
    return 1;
  }
}

}  // namespace wecopt::cli
