// run.h5: the HDF5 run file (h5_file.hpp), a sink of run_scenario beside timeseries.csv.
//   /timeseries/<column>     float64 per sample, the columns of physics/columns.hpp (the CSV's
//                            names), attributes units and description
//   /energy_balance/<name>   float64 per sample: the energy balance from the first sample to this
//                            one (physics/analysis.hpp energy_balance), J
//   /summary/<key>           the scalars of summary.json (nested objects as groups), units and
//                            description from the summary table (physics/summary_keys.hpp)
//   attributes of /          format ("buoyscope-run 1"), scenario (scenario.resolved.toml's text)
// Samples are buffered one chunk per dataset and appended as the run goes (memory independent of
// the run's length); the file is renamed into place when the run completes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "run/h5_file.hpp"
#include "run/run.hpp"

namespace bs::run {

class RunH5 final : public SampleSink {
 public:
  RunH5(const std::string& path, std::string scenario_toml);
  void add(const Sample& s) override;
  void finish(const Model& model, const RunAnalysis& analysis) override;
  std::vector<std::string> files() const override { return {name_}; }

  // The /energy_balance datasets: name, description.
  static const std::vector<std::pair<std::string, std::string>>& energy_datasets();

 private:
  void flush();
  H5File file_;
  std::string name_;  // the file's name inside the run folder
  std::string scenario_;
  std::vector<int> ids_;                  // timeseries columns, then energy datasets
  int time_id_ = -1;                      // /time, the dimension of them all
  std::vector<std::vector<double>> buf_;  // one chunk per dataset
  Sample first_;
  bool have_first_ = false;
};

}  // namespace bs::run
