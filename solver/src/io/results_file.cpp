#include "wecopt/solver/results_file.hpp"

#include <H5Cpp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "wecopt/solver/simulation_view.hpp"

namespace wecopt {

std::mutex& hdf5_mutex() {
  static std::mutex m;
  return m;
}

struct ResultsWriter::File {
  H5::H5File h5;
};

namespace {

std::string snapshot_name(int index) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%06d", index);
  return buf;
}

template <class T>
const H5::PredType& h5type();
template <>
const H5::PredType& h5type<double>() { return H5::PredType::NATIVE_DOUBLE; }
template <>
const H5::PredType& h5type<float>() { return H5::PredType::NATIVE_FLOAT; }
template <>
const H5::PredType& h5type<std::uint8_t>() { return H5::PredType::NATIVE_UINT8; }
template <>
const H5::PredType& h5type<std::int32_t>() { return H5::PredType::NATIVE_INT32; }

template <class T>
void write_dataset(H5::Group& g, const std::string& name, const std::vector<T>& v, hsize_t cols = 1) {
  hsize_t dims[2] = {cols > 1 ? v.size() / cols : v.size(), cols};
  H5::DataSpace space(cols > 1 ? 2 : 1, dims);
  auto ds = g.createDataSet(name, h5type<T>(), space);
  if (!v.empty()) ds.write(v.data(), h5type<T>());
}

void write_string_attribute(H5::H5Object& o, const std::string& name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, std::max<std::size_t>(value.size(), 1));
  H5::DataSpace scalar;
  if (o.attrExists(name)) o.removeAttr(name);
  o.createAttribute(name, type, scalar).write(type, value);
}

void write_double_attribute(H5::H5Object& o, const std::string& name, double value) {
  H5::DataSpace scalar;
  if (o.attrExists(name)) o.removeAttr(name);
  o.createAttribute(name, H5::PredType::NATIVE_DOUBLE, scalar).write(H5::PredType::NATIVE_DOUBLE, &value);
}

double read_double_attribute(const H5::H5Object& o, const std::string& name) {
  double v = 0;
  o.openAttribute(name).read(H5::PredType::NATIVE_DOUBLE, &v);
  return v;
}

template <class T>
std::vector<T> read_dataset(const H5::Group& g, const std::string& name) {
  auto ds = g.openDataSet(name);
  const hssize_t n = ds.getSpace().getSimpleExtentNpoints();
  std::vector<T> v(static_cast<std::size_t>(n));
  if (n > 0) ds.read(v.data(), h5type<T>());
  return v;
}

}  // namespace

ResultsWriter::ResultsWriter(const std::string& path, bool resume, int keep_snapshots) : path_(path) {
  std::lock_guard lock(hdf5_mutex());
  H5::Exception::dontPrint();
  file_ = std::make_unique<File>();
  if (resume && std::filesystem::exists(path)) {
    file_->h5 = H5::H5File(path, H5F_ACC_RDWR);
    if (file_->h5.nameExists("snapshots")) {
      auto g = file_->h5.openGroup("snapshots");
      for (int i = 0; g.nameExists(snapshot_name(i)); ++i) {
        if (i >= keep_snapshots) {
          g.unlink(snapshot_name(i));
          continue;
        }
        snapshot_times_.push_back(read_double_attribute(g.openGroup(snapshot_name(i)), "time"));
      }
      snapshots_ = static_cast<int>(snapshot_times_.size());
    }
  } else {
    file_->h5 = H5::H5File(path, H5F_ACC_TRUNC);
  }
  if (!file_->h5.nameExists("snapshots")) file_->h5.createGroup("snapshots");
  if (!file_->h5.nameExists("series")) file_->h5.createGroup("series");
}

ResultsWriter::~ResultsWriter() {
  std::lock_guard lock(hdf5_mutex());
  file_.reset();
}

void ResultsWriter::write_metadata(const nlohmann::json& canonical, const std::string& version) {
  std::lock_guard lock(hdf5_mutex());
  H5::Group root = file_->h5.openGroup("/");
  write_string_attribute(root, "case", canonical.dump());
  write_string_attribute(root, "solver_version", version);
}

void ResultsWriter::write_snapshot(int index, const SimulationView& sim) {
  const auto& p = sim.particles();
  const std::size_t n = p.size();
  std::vector<float> x(n), z(n), u(n), w(n), pr(n), rho(n), vort(n), xyz(3 * n);
  std::vector<std::uint8_t> kind(n);
  std::vector<std::int32_t> id(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = static_cast<float>(p.x[i]), z[i] = static_cast<float>(p.z[i]);
    u[i] = static_cast<float>(p.u[i]), w[i] = static_cast<float>(p.w[i]);
    pr[i] = static_cast<float>(p.p[i]), rho[i] = static_cast<float>(p.rho[i]);
    vort[i] = static_cast<float>(sim.vorticity(i));
    kind[i] = static_cast<std::uint8_t>(p.kind[i]);
    id[i] = p.id[i];
    xyz[3 * i] = x[i], xyz[3 * i + 1] = 0, xyz[3 * i + 2] = z[i];
  }
  std::lock_guard lock(hdf5_mutex());
  auto snaps = file_->h5.openGroup("snapshots");
  const std::string name = snapshot_name(index);
  if (snaps.nameExists(name)) snaps.unlink(name);
  auto g = snaps.createGroup(name);
  write_double_attribute(g, "time", sim.time());
  write_dataset(g, "x", x), write_dataset(g, "z", z), write_dataset(g, "u", u), write_dataset(g, "w", w);
  write_dataset(g, "p", pr), write_dataset(g, "rho", rho), write_dataset(g, "vorticity", vort);
  write_dataset(g, "kind", kind), write_dataset(g, "id", id), write_dataset(g, "xyz", xyz, 3);
  snapshot_times_.resize(index);
  snapshot_times_.push_back(sim.time());
  count_ = n;
  snapshots_ = index + 1;
  file_->h5.flush(H5F_SCOPE_GLOBAL);
  write_xdmf();
}

void ResultsWriter::write_series(const std::vector<std::shared_ptr<Monitor>>& monitors) {
  std::lock_guard lock(hdf5_mutex());
  auto series = file_->h5.openGroup("series");
  for (const auto& m : monitors) {
    if (series.nameExists(m->name())) series.unlink(m->name());
    auto g = series.createGroup(m->name());
    for (const auto& s : m->series()) {
      write_dataset(g, s.name, s.values);
      auto ds = g.openDataSet(s.name);
      write_string_attribute(ds, "unit", s.unit);
    }
  }
}

void ResultsWriter::flush() {
  std::lock_guard lock(hdf5_mutex());
  file_->h5.flush(H5F_SCOPE_GLOBAL);
}

void ResultsWriter::write_xdmf() const {
  const auto h5name = std::filesystem::path(path_).filename().string();
  const auto xdmf = std::filesystem::path(path_).replace_extension(".xdmf");
  const auto tmp = xdmf.string() + ".tmp";
  {
    std::ofstream o(tmp);
    o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n<Domain>\n"
         "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < snapshot_times_.size(); ++k) {
      const std::string g = h5name + ":/snapshots/" + snapshot_name(static_cast<int>(k));
      // Particle counts are fixed for a run: the first snapshot's count holds.
      o << "<Grid Name=\"t" << k << "\" GridType=\"Uniform\">\n<Time Value=\"" << snapshot_times_[k] << "\"/>\n"
        << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << count_ << "\"/>\n"
        << "<Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"" << count_
        << " 3\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" << g << "/xyz</DataItem></Geometry>\n";
      for (const char* f : {"u", "w", "p", "rho", "vorticity"})
        o << "<Attribute Name=\"" << f << "\" Center=\"Node\"><DataItem Dimensions=\"" << count_
          << "\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" << g << "/" << f << "</DataItem></Attribute>\n";
      o << "<Attribute Name=\"kind\" Center=\"Node\"><DataItem Dimensions=\"" << count_
        << "\" NumberType=\"UChar\" Precision=\"1\" Format=\"HDF\">" << g << "/kind</DataItem></Attribute>\n</Grid>\n";
    }
    o << "</Grid>\n</Domain>\n</Xdmf>\n";
  }
  std::filesystem::rename(tmp, xdmf);
}

namespace {
nlohmann::json read_case_metadata_unchecked(const std::string& path) {
  std::lock_guard lock(hdf5_mutex());
  H5::Exception::dontPrint();
  H5::H5File f(path, H5F_ACC_RDONLY);
  H5::Group root = f.openGroup("/");
  if (!root.attrExists("case")) return nullptr;
  H5::Attribute a = root.openAttribute("case");
  std::string text;
  a.read(a.getStrType(), text);
  return nlohmann::json::parse(text);
}

std::vector<double> read_snapshot_times_unchecked(const std::string& path) {
  std::lock_guard lock(hdf5_mutex());
  H5::Exception::dontPrint();
  H5::H5File f(path, H5F_ACC_RDONLY);
  std::vector<double> t;
  if (!f.nameExists("snapshots")) return t;
  auto g = f.openGroup("snapshots");
  for (int i = 0; g.nameExists(snapshot_name(i)); ++i) t.push_back(read_double_attribute(g.openGroup(snapshot_name(i)), "time"));
  return t;
}

Snapshot read_snapshot_unchecked(const std::string& path, int index) {
  std::lock_guard lock(hdf5_mutex());
  H5::Exception::dontPrint();
  H5::H5File f(path, H5F_ACC_RDONLY);
  auto g = f.openGroup("snapshots/" + snapshot_name(index));
  Snapshot s;
  s.time = read_double_attribute(g, "time");
  s.x = read_dataset<float>(g, "x"), s.z = read_dataset<float>(g, "z");
  s.u = read_dataset<float>(g, "u"), s.w = read_dataset<float>(g, "w");
  s.p = read_dataset<float>(g, "p"), s.rho = read_dataset<float>(g, "rho");
  s.vorticity = read_dataset<float>(g, "vorticity");
  s.kind = read_dataset<std::uint8_t>(g, "kind");
  return s;
}

std::map<std::string, std::map<std::string, std::vector<double>>> read_all_series_unchecked(const std::string& path) {
  std::lock_guard lock(hdf5_mutex());
  H5::Exception::dontPrint();
  H5::H5File f(path, H5F_ACC_RDONLY);
  std::map<std::string, std::map<std::string, std::vector<double>>> out;
  if (!f.nameExists("series")) return out;
  auto series = f.openGroup("series");
  for (hsize_t i = 0; i < series.getNumObjs(); ++i) {
    const std::string m = series.getObjnameByIdx(i);
    auto g = series.openGroup(m);
    for (hsize_t k = 0; k < g.getNumObjs(); ++k) {
      const std::string s = g.getObjnameByIdx(k);
      out[m][s] = read_dataset<double>(g, s);
    }
  }
  return out;
}

// HDF5's C++ exceptions are not std::exceptions: a caller that catches
// those (the analysis, wecopt validate's report) would otherwise end the
// process on an unreadable file. This names the file and HDF5's reason.
template <class Read>
auto reading(const std::string& path, Read read) {
  try {
    return read();
  } catch (const H5::Exception& e) {
    throw std::runtime_error("cannot read " + path + ": " + e.getDetailMsg() +
                             " (another process writing it, or a file left half-written)");
  }
}
}  // namespace

std::vector<double> read_snapshot_times(const std::string& path) {
  return reading(path, [&] { return read_snapshot_times_unchecked(path); });
}

nlohmann::json read_case_metadata(const std::string& path) {
  return reading(path, [&] { return read_case_metadata_unchecked(path); });
}

Snapshot read_snapshot(const std::string& path, int index) {
  return reading(path, [&] { return read_snapshot_unchecked(path, index); });
}

std::map<std::string, std::map<std::string, std::vector<double>>> read_all_series(const std::string& path) {
  return reading(path, [&] { return read_all_series_unchecked(path); });
}

}  // namespace wecopt
