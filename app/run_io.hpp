// Writing a run's outputs: timeseries.csv (streamed to a temporary file, renamed when the run
// completes so an earlier good file is never left half-overwritten), summary.json and
// scenario.resolved.toml.
#pragma once

#include <cstdio>
#include <string>

#include "physics/simulation.hpp"

namespace bs::app {

extern const char* const kTimeseriesHeader;

class TimeseriesWriter {
 public:
  explicit TimeseriesWriter(const std::string& path);
  ~TimeseriesWriter();  // an unfinished file is removed, the old one kept
  void write(const Sample& s);
  void finish();  // flush, close, rename into place

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

}  // namespace bs::app
