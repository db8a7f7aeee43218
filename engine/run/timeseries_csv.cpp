// The time-series CSV; see timeseries_csv.hpp.
#include "run/timeseries_csv.hpp"

#include <cstdio>

#include "physics/columns.hpp"

namespace bs::run {

TimeseriesCsv::TimeseriesCsv(const std::string& path) : file_(path) {
  const std::string h = column_header() + "\n";
  file_.write(h.data(), h.size());
}

void TimeseriesCsv::add(const Sample& s) {
  char buf[32];
  std::string line;
  for (const auto& c : sample_columns()) {
    const int n = std::snprintf(buf, sizeof buf, "%.9g", c.get(s) + 0.0);  // + 0.0: no "-0"
    if (!line.empty()) line += ',';
    line.append(buf, static_cast<size_t>(n));
  }
  line += '\n';
  file_.write(line.data(), line.size());
}

}  // namespace bs::run
