// The time-series CSV; see timeseries_csv.hpp.
#include "run/timeseries_csv.hpp"

#include <cstdio>
#include <filesystem>

#include "physics/columns.hpp"

namespace bs::run {

TimeseriesCsv::TimeseriesCsv(const std::string& path)
    : path_(path), file_(path), name_(std::filesystem::path(path).filename().string()) {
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

namespace bs::run {

std::string TimeseriesCsv::column_description() {
  auto field = [](const std::string& x) {
    std::string q = "\"";
    for (char c : x) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::string t = "name,unit,description\n";
  for (const auto& c : sample_columns())
    t += std::string(c.name) + "," + field(c.unit) + "," + field(c.description) + "\n";
  return t;
}

namespace {
// timeseries.csv -> timeseries.columns.csv
std::string columns_name(std::string base) {
  if (base.size() > 4 && base.compare(base.size() - 4, 4, ".csv") == 0)
    base.resize(base.size() - 4);
  return base + ".columns.csv";
}
}  // namespace

void TimeseriesCsv::finish(const Model&, const RunAnalysis&) {
  write_file_atomic(columns_name(path_), column_description());
  file_.commit();
}

std::vector<std::string> TimeseriesCsv::files() const {
  return {name_, columns_name(name_)};
}

}  // namespace bs::run
