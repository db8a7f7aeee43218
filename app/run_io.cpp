// Time-series CSV writer; see run_io.hpp.
#include "run_io.hpp"

#include "physics/columns.hpp"

namespace bs::app {

TimeseriesWriter::TimeseriesWriter(const std::string& path) : file_(path) {
  const std::string h = column_header() + "\n";
  file_.write(h.data(), h.size());
}

void TimeseriesWriter::write(const Sample& s) {
  char buf[32];
  std::string line;
  for (const auto& c : sample_columns()) {
    const int n = std::snprintf(buf, sizeof buf, "%.9g", c.get(s));
    if (!line.empty()) line += ',';
    line.append(buf, static_cast<size_t>(n));
  }
  line += '\n';
  file_.write(line.data(), line.size());
}

void TimeseriesWriter::finish() {
  file_.commit();
}

}  // namespace bs::app
