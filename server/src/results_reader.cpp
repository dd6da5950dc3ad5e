#include "wecopt/server/results_reader.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>

namespace wecopt::server {
namespace {

// HDF5 prints its error stack by default; here a missing dataset is an
// answer (404), not a message on the server's terminal.
struct QuietErrors {
  H5E_auto2_t fn = nullptr;
  void* data = nullptr;
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &fn, &data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, fn, data); }
};

// An hid_t closed by its own close function.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

std::vector<std::string> child_names(hid_t group) {
  std::vector<std::string> names;
  auto visit = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, visit, &names);
  return names;
}

bool exists(hid_t loc, const std::string& path) { return H5Lexists(loc, path.c_str(), H5P_DEFAULT) > 0; }

std::vector<double> read_doubles(hid_t loc, const std::string& path) {
  Handle ds(H5Dopen2(loc, path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.ok()) throw ResultsFileError("no dataset " + path);
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<double> v(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  if (!v.empty() && H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw ResultsFileError("cannot read dataset " + path);
  return v;
}

std::size_t dataset_size(hid_t loc, const std::string& path) {
  Handle ds(H5Dopen2(loc, path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.ok()) return 0;
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  return static_cast<std::size_t>(std::max<hssize_t>(H5Sget_simple_extent_npoints(space.get()), 0));
}

double read_time_attribute(hid_t loc, const std::string& group) {
  Handle a(H5Aopen_by_name(loc, group.c_str(), "time", H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  double t = 0;
  if (!a.ok() || H5Aread(a.get(), H5T_NATIVE_DOUBLE, &t) < 0)
    throw ResultsFileError(group + " has no time attribute");
  return t;
}

std::string read_string_attribute(hid_t loc, const std::string& object, const char* name) {
  if (H5Aexists_by_name(loc, object.c_str(), name, H5P_DEFAULT) <= 0) return "";
  Handle a(H5Aopen_by_name(loc, object.c_str(), name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) return "";
  if (H5Tis_variable_str(type.get()) > 0) {
    char* s = nullptr;
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    if (H5Aread(a.get(), mem.get(), &s) < 0 || !s) return "";
    std::string out(s);
    H5free_memory(s);
    return out;
  }
  std::string out(H5Tget_size(type.get()), '\0');
  if (H5Aread(a.get(), type.get(), out.data()) < 0) return "";
  out.erase(std::find(out.begin(), out.end(), '\0'), out.end());
  return out;
}

std::string snapshot_group(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "/snapshots/%06d", index);
  return name;
}

}  // namespace

const std::vector<std::string>& snapshot_field_names() {
  static const std::vector<std::string> names = {"x", "z", "u", "w", "p", "rho", "vorticity", "kind"};
  return names;
}

ResultsFile::ResultsFile(const std::string& path) : path_(path) {
  QuietErrors quiet;
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw ResultsFileError("cannot open " + path + " as HDF5");
}

ResultsFile::~ResultsFile() { H5Fclose(static_cast<hid_t>(file_)); }

std::vector<SnapshotInfo> ResultsFile::snapshots() const {
  QuietErrors quiet;
  const hid_t f = static_cast<hid_t>(file_);
  std::vector<SnapshotInfo> out;
  if (!exists(f, "/snapshots")) return out;
  Handle g(H5Gopen2(f, "/snapshots", H5P_DEFAULT), H5Gclose);
  for (const std::string& name : child_names(g.get())) {
    char* end = nullptr;
    const long index = std::strtol(name.c_str(), &end, 10);
    if (*end != '\0') continue;
    out.push_back({static_cast<int>(index), read_time_attribute(f, "/snapshots/" + name)});
  }
  std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.index < b.index; });
  return out;
}

Snapshot ResultsFile::snapshot(int index, const std::vector<std::string>& fields) const {
  QuietErrors quiet;
  const hid_t f = static_cast<hid_t>(file_);
  const std::string g = snapshot_group(index);
  if (!exists(f, "/snapshots") || !exists(f, g)) throw ResultsFileError("no snapshot " + g);
  Snapshot s;
  s.info = {index, read_time_attribute(f, g)};
  for (const std::string& name : fields) s.fields.push_back({name, read_doubles(f, g + "/" + name)});
  return s;
}

std::vector<SeriesInfo> ResultsFile::series() const {
  QuietErrors quiet;
  const hid_t f = static_cast<hid_t>(file_);
  std::vector<SeriesInfo> out;
  if (!exists(f, "/series")) return out;
  Handle root(H5Gopen2(f, "/series", H5P_DEFAULT), H5Gclose);
  for (const std::string& monitor : child_names(root.get())) {
    Handle g(H5Gopen2(root.get(), monitor.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g.ok()) continue;
    for (const std::string& name : child_names(g.get())) {
      if (name == "time") continue;
      const std::string path = "/series/" + monitor + "/" + name;
      out.push_back({monitor, name, read_string_attribute(f, path, "unit"), dataset_size(f, path)});
    }
  }
  return out;
}

std::optional<SeriesData> ResultsFile::series(const std::string& monitor,
                                              const std::string& name) const {
  QuietErrors quiet;
  const hid_t f = static_cast<hid_t>(file_);
  const std::string group = "/series/" + monitor, path = group + "/" + name;
  if (name == "time" || !exists(f, "/series") || !exists(f, group) || !exists(f, path))
    return std::nullopt;
  SeriesData d;
  d.values = read_doubles(f, path);
  if (exists(f, group + "/time")) d.time = read_doubles(f, group + "/time");
  d.info = {monitor, name, read_string_attribute(f, path, "unit"), d.values.size()};
  return d;
}

}  // namespace wecopt::server
