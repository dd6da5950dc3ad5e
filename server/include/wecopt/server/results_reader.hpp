#pragma once
// Reads a case's results.h5 for the API, in the solver's layout:
//   /snapshots/<6-digit index>/{x,z,u,w,p,rho,vorticity,kind}, attribute `time`
//   /series/<monitor>/<name> (attribute `unit`) and /series/<monitor>/time
// Kept in this one file so a change of layout is a change here only.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace wecopt::server {

class ResultsFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SnapshotInfo {
  int index = 0;
  double time = 0;
};

struct SnapshotField {
  std::string name;
  std::vector<double> values;
};

struct Snapshot {
  SnapshotInfo info;
  std::vector<SnapshotField> fields;  // in the order asked for
};

struct SeriesInfo {
  std::string monitor, name, unit;
  std::size_t samples = 0;
};

struct SeriesData {
  SeriesInfo info;
  std::vector<double> time, values;
};

// The per-particle fields a snapshot holds.
const std::vector<std::string>& snapshot_field_names();

class ResultsFile {
 public:
  explicit ResultsFile(const std::string& path);  // throws ResultsFileError
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  std::vector<SnapshotInfo> snapshots() const;
  Snapshot snapshot(int index, const std::vector<std::string>& fields) const;
  std::vector<SeriesInfo> series() const;
  std::optional<SeriesData> series(const std::string& monitor, const std::string& name) const;

 private:
  long long file_;  // hid_t, kept out of this header
  std::string path_;
};

}  // namespace wecopt::server
