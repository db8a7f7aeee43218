// timeseries.csv: one row per sample with the columns of physics/columns.hpp (%.9g), streamed to
// a temporary file and renamed when the run completes.
#pragma once

#include <string>

#include "core/atomic_file.hpp"
#include "run/run.hpp"

namespace bs::run {

class TimeseriesCsv final : public SampleSink {
 public:
  explicit TimeseriesCsv(const std::string& path);
  void add(const Sample& s) override;
  void finish(const Model&, const RunAnalysis&) override { file_.commit(); }
  std::vector<std::string> files() const override { return {name_}; }

 private:
  AtomicFile file_;
  std::string name_;
};

}  // namespace bs::run
