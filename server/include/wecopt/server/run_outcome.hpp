#pragma once
// What the store keeps of a run, whichever executor ran it: the figures of
// merit from summary.json, every file of the case's folder with its
// checksum, or the failure and whether it is worth another attempt.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/db/records.hpp"

namespace wecopt::db {
class Store;
}

namespace wecopt::server {

// summary["figures"] is {monitor: {figure: value}}; a figure is stored as
// "monitor.figure". Non-numeric values are skipped.
std::map<std::string, double> flatten_figures(const nlohmann::json& figures);

// The case's files (not its checkpoint), with paths relative to data_dir.
std::vector<db::Artifact> collect_artifacts(const std::filesystem::path& data_dir,
                                            const std::filesystem::path& case_dir);

// DATA/cases/<id>: where a case runs, on this machine or a cluster node.
std::filesystem::path case_folder(const std::filesystem::path& data_dir, std::int64_t case_id);

// Creates the case's folder; an attempt that finds a checkpoint there
// continues from it, which the store counts as a resume.
void prepare_case_folder(db::Store& store, const std::filesystem::path& data_dir,
                         std::int64_t case_id);

// A run that reached its end time: its figures and files, stored.
void record_success(db::Store& store, const std::filesystem::path& data_dir, std::int64_t case_id,
                    const nlohmann::json& summary, double wall_seconds);

enum class RunFailure {
  invalid_case,  // the case cannot run: no retry
  permanent,     // the run blew up, or outgrew its resources, and would again: no retry
  transient,     // I/O, a node or a time limit: retried while attempts remain
};
// Stores the failure; returns the case's new state (queued for a retry, or failed).
db::CaseState record_failure(db::Store& store, std::int64_t case_id, RunFailure kind,
                             const std::string& message, int max_attempts);

}  // namespace wecopt::server
