// timeseries.csv: one row per sample with the columns of physics/columns.hpp (%.9g), streamed to
// a temporary file and renamed when the run completes; beside it timeseries.columns.csv, the
// column description (name, unit, description: RFC 4180 CSV, the same table).
#pragma once

#include <string>

#include "core/atomic_file.hpp"
#include "run/run.hpp"

namespace bs::run {

class TimeseriesCsv final : public SampleSink {
 public:
  explicit TimeseriesCsv(const std::string& path);
  void add(const Sample& s) override;
  void finish(const Model&, const RunAnalysis&) override;

  // The column description file's text.
  static std::string column_description();
  // The CSV and its column description (name.columns.csv).
  std::vector<std::string> files() const override;

 private:
  std::string path_;
  AtomicFile file_;
  std::string name_;
};

}  // namespace bs::run
