#pragma once
// results.h5: what a run leaves behind, and the only code that touches HDF5.
//   /                       attributes: case (canonical JSON), solver_version
//   /series/<monitor>/<s>   float64 time series, attribute unit
//   /snapshots/<000000>/    x, z, u, w, p, rho, vorticity (float32), kind (uint8),
//                           id (int32), xyz (N x 3 float32, for ParaView); attribute time
// HDF5 here is not thread-safe: every access takes hdf5_mutex(), so runs on
// several threads of one process (the service's workers) can share it.
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/solver/monitor.hpp"

namespace wecopt {

class SimulationView;

std::mutex& hdf5_mutex();

class ResultsWriter {
 public:
  // A fresh file, or (resume) the existing one with snapshots from
  // `keep_snapshots` on removed: they lie after the checkpoint.
  ResultsWriter(const std::string& path, bool resume, int keep_snapshots);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  void write_metadata(const nlohmann::json& canonical, const std::string& solver_version);
  void write_snapshot(int index, const SimulationView& sim);
  void write_series(const std::vector<std::shared_ptr<Monitor>>& monitors);
  void flush();
  int snapshot_count() const { return snapshots_; }

 private:
  struct File;
  std::unique_ptr<File> file_;
  std::string path_;
  int snapshots_ = 0;
  std::vector<double> snapshot_times_;
  std::size_t count_ = 0;
  void write_xdmf() const;
};

struct Snapshot {
  double time = 0;
  std::vector<float> x, z, u, w, p, rho, vorticity;
  std::vector<std::uint8_t> kind;
};

// Reading a finished (or running) file: for analysis, the service and tests.
std::vector<double> read_snapshot_times(const std::string& path);
Snapshot read_snapshot(const std::string& path, int index);
// The canonical case the run wrote (`write_metadata`); null when absent.
nlohmann::json read_case_metadata(const std::string& path);
// monitor -> series name -> values
std::map<std::string, std::map<std::string, std::vector<double>>> read_all_series(const std::string& path);

}  // namespace wecopt
