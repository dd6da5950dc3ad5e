#pragma once
// Something that watches a running simulation and records time series and
// figures of merit: gauges, and the devices' chamber, crest and body signals.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wecopt {

class SimulationView;

struct Series {
  std::string name;   // dataset name, e.g. "eta"
  std::string unit;   // e.g. "m"
  std::vector<double> values;
};

class Monitor {
 public:
  virtual ~Monitor() = default;
  // Group name in results.h5 (under /series/<name>) and in the summary.
  virtual std::string name() const = 0;
  virtual void start(const SimulationView& sim) {}
  // Called every sample interval, at t = 0 included.
  virtual void sample(const SimulationView& sim) = 0;
  // Time series recorded so far; every series has one value per sample.
  virtual const std::vector<Series>& series() const = 0;
  // Scalar figures of merit of the run so far (e.g. EEI), for summary.json.
  virtual nlohmann::json figures() const { return nlohmann::json::object(); }
  // State to carry through a checkpoint (series are restored by the runner).
  virtual nlohmann::json save() const { return nlohmann::json::object(); }
  virtual void restore(const nlohmann::json& state) {}
  // Series restored from a checkpoint; override where values live elsewhere.
  virtual void restore_series(const std::vector<Series>& s) = 0;
};

// A monitor whose state is exactly its series: most gauges.
class SeriesMonitor : public Monitor {
 public:
  const std::vector<Series>& series() const override { return series_; }
  void restore_series(const std::vector<Series>& s) override { series_ = s; }

 protected:
  std::vector<Series> series_;
};

}  // namespace wecopt
