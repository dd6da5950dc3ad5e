#pragma once
// What the study engine needs to know of a device kind: its knobs (the
// variables a study may vary, with the ranges the device accepts), its
// figures of merit, how a design becomes a case, and how a finished case's
// figures are read. Devices register themselves in this table; the engine,
// the service and the CLI look kinds up here and nowhere else.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/db/records.hpp"
#include "wecopt/optimizer/evaluation.hpp"
#include "wecopt/optimizer/study_spec.hpp"

namespace wecopt::server {

struct DeviceVariable {
  std::string name;
  double min = 0, max = 0;  // what the device's geometry accepts
  std::string unit;
};

struct DeviceFigure {
  std::string name;  // as a study's objective names it, e.g. "EEI"
  std::string unit;
};

// (fixed parameters, variables by name, sea state as sea_state_json gives
// it, dx / depth) -> a case file. Throws std::invalid_argument naming the
// parameter when the fixed parameters do not describe a device.
using CaseBuilder = std::function<nlohmann::json(
    const nlohmann::json& fixed, const nlohmann::json& variables, const nlohmann::json& sea_state,
    double dx_fraction)>;

// The figures of a succeeded case, by the names in DeviceBuilder::figures.
// Throws std::runtime_error when the case lacks one.
using FigureReader =
    std::function<opt::Figures(const db::CaseRecord& c, const std::filesystem::path& data_dir)>;

struct DeviceBuilder {
  std::string kind;     // the study's "device", e.g. "owc"
  std::string summary;  // one line, for --help and errors
  std::vector<DeviceVariable> variables;
  std::vector<DeviceFigure> figures;
  CaseBuilder build_case;
  FigureReader read_figures;
};

// Adds or replaces a device kind.
void register_device_builder(DeviceBuilder builder);
// Every registered kind, the built-in ones included, sorted by kind.
std::vector<DeviceBuilder> device_builders();
// nullptr for an unknown kind.
std::shared_ptr<const DeviceBuilder> find_device_builder(const std::string& kind);
// The names parse_study checks a study against.
std::vector<opt::DeviceVocabulary> device_vocabularies();

// The common FigureReader: each figure is a stored result of the case,
// e.g. {"EEI", "owc.eei"} reads results["owc.eei"] (the solver's summary
// figures, stored as "monitor.figure").
FigureReader figures_from_results(std::vector<std::pair<std::string, std::string>> figure_to_result);

}  // namespace wecopt::server
