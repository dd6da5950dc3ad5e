#pragma once
// What the store keeps of a finished run: the figures of merit from
// summary.json, and every file of the case's folder with its checksum.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/db/records.hpp"

namespace wecopt::server {

// summary["figures"] is {monitor: {figure: value}}; a figure is stored as
// "monitor.figure". Non-numeric values are skipped.
std::map<std::string, double> flatten_figures(const nlohmann::json& figures);

// The case's files (not its checkpoint), with paths relative to data_dir.
std::vector<db::Artifact> collect_artifacts(const std::filesystem::path& data_dir,
                                            const std::filesystem::path& case_dir);

}  // namespace wecopt::server
