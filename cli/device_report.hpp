#pragma once
// The device part of `wecopt analyze`: the OWC's and the overtopping
// ramp's figures of merit recomputed from a results directory by
// devices::device_figures, and their printed table.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace wecopt::cli {

// {"owc_chamber": ..., "owc_vorticity": ...} or {"overtopping": ...}; empty
// when the run had no device. `start` and `until`, when given, replace
// the window the case asked for (each end on its own).
nlohmann::json device_report(const std::string& dir, const nlohmann::json& summary_figures,
                             std::optional<double> start, std::optional<double> until);

// Beside the overtopping rate against the target height, the same rate
// against the incident height that the two-gauge reflection analysis
// measured, when the run has both ("devices.overtopping.at_incident_height").
void add_overtopping_at_incident_height(nlohmann::json& analysis);

void print_device_report(const nlohmann::json& devices);

}  // namespace wecopt::cli
