// Writing a run's time series: timeseries.csv, one row per sample with the columns of
// physics/columns.hpp, streamed to a temporary file and renamed when the run completes (an earlier
// good file is never left half-overwritten).
#pragma once

#include <memory>
#include <string>

#include "core/atomic_file.hpp"
#include "physics/simulation.hpp"

namespace bs::app {

class TimeseriesWriter {
 public:
  explicit TimeseriesWriter(const std::string& path);
  void write(const Sample& s);
  void finish();  // flush, close, rename into place

 private:
  AtomicFile file_;
};

}  // namespace bs::app
