// The sweep table; see table.hpp.
#include "sweep/table.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "core/atomic_file.hpp"
#include "core/params.hpp"
#include "core/version.hpp"
#include "physics/summary_keys.hpp"
#include "run/h5_file.hpp"
#include "run/summary.hpp"

namespace bs::sweep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TableColumn text_column(const std::string& name, const std::string& what, std::size_t rows) {
  TableColumn c;
  c.name = name;
  c.description = what;
  c.text.assign(rows, "");
  return c;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos &&
      (s.empty() || (s.front() != ' ' && s.back() != ' ')))
    return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The summary columns: every scalar of the done cases' summaries, in order of first appearance.
void add_summary_columns(const std::vector<CaseRecord>& records, Table& t) {
  std::map<std::string, std::size_t> index;
  std::vector<TableColumn> cols;
  for (std::size_t row = 0; row < records.size(); ++row) {
    if (records[row].status != Status::done) continue;
    for (const auto& v :
         run::json_scalars(records[row].summary, records[row].id + "/summary.json")) {
      auto it = index.find(v.key);
      if (it == index.end()) {
        TableColumn c = text_column(v.key, summary_description(v.key), records.size());
        c.units = summary_unit(v.key);
        c.numeric = true;
        c.number.assign(records.size(), kNaN);
        it = index.emplace(v.key, cols.size()).first;
        cols.push_back(std::move(c));
      }
      TableColumn& c = cols[it->second];
      c.text[row] = v.text;
      if (v.kind == run::JsonScalar::String || v.kind == run::JsonScalar::Bool) c.numeric = false;
      c.number[row] = v.number;
    }
  }
  for (auto& c : cols) {
    if (!c.numeric) c.number.clear();
    t.columns.push_back(std::move(c));
  }
}

}  // namespace

Table make_table(const Sweep& sweep, const std::vector<CaseRecord>& records) {
  Table t;
  t.rows = records.size();
  const auto& cases = sweep.cases();
  TableColumn id = text_column("case", "case id (the folder cases/<case>)", t.rows);
  TableColumn status = text_column("status", "done, failed or pending", t.rows);
  for (std::size_t r = 0; r < t.rows; ++r) {
    id.text[r] = records[r].id;
    status.text[r] = status_name(records[r].status);
  }
  t.columns.push_back(std::move(id));
  t.columns.push_back(std::move(status));
  for (std::size_t k = 0; k < sweep.keys().size(); ++k) {
    const ParamSpec* spec = ParamTable::global().find(sweep.keys()[k]);
    TableColumn c = text_column(spec->key, spec->help, t.rows);
    c.units = spec->unit;
    c.numeric = true;
    for (std::size_t r = 0; r < t.rows; ++r) {
      c.text[r] = cases[r].values[k].text;
      c.numeric = c.numeric && cases[r].values[k].numeric;
    }
    if (c.numeric)
      for (std::size_t r = 0; r < t.rows; ++r) c.number.push_back(cases[r].values[k].number);
    t.columns.push_back(std::move(c));
  }
  if (!sweep.spec().perturb.empty()) {
    TableColumn c = text_column("replica", "perturbation replica (0-based)", t.rows);
    c.numeric = true;
    for (std::size_t r = 0; r < t.rows; ++r) {
      c.text[r] = std::to_string(cases[r].replica);
      c.number.push_back(cases[r].replica);
    }
    t.columns.push_back(std::move(c));
  }
  add_summary_columns(records, t);
  TableColumn err = text_column("error", "why the case failed (empty when done)", t.rows);
  for (std::size_t r = 0; r < t.rows; ++r)
    if (records[r].status == Status::failed) err.text[r] = records[r].error;
  t.columns.push_back(std::move(err));
  return t;
}

std::string table_csv(const Table& t) {
  std::string out;
  for (std::size_t c = 0; c < t.columns.size(); ++c)
    out += (c ? "," : "") + csv_field(t.columns[c].name);
  out += "\n";
  for (std::size_t r = 0; r < t.rows; ++r) {
    for (std::size_t c = 0; c < t.columns.size(); ++c)
      out += (c ? "," : "") + csv_field(t.columns[c].text[r]);
    out += "\n";
  }
  return out;
}

void write_table_h5(const Sweep& sweep, const Table& t, const std::string& path) {
  run::H5File f(path);
  f.attribute("/", "format", "buoyscope-sweep 1");
  f.attribute("/", "program", provenance().program);
  f.attribute("/", "version", provenance().version);
  f.attribute("/", "commit", provenance().commit);
  f.attribute("/", "build_type", provenance().build_type);
  f.attribute("/", "sweep_file", sweep.spec().path);
  f.attribute("/", "sweep", sweep.spec().text);
  f.attribute("/", "base", sweep.spec().base);
  std::vector<std::string> names;
  for (const auto& c : t.columns) names.push_back(c.name);
  f.attribute("/", "columns", names);
  f.group("/table");
  for (const auto& c : t.columns) {
    if (c.numeric)
      f.column("/table/" + c.name, c.number, c.units, c.description);
    else
      f.column("/table/" + c.name, c.text, c.units, c.description);
  }
  // netCDF-4 conventions: the case ids are the dimension `case` of every column, and the columns
  // are also linked at the root, so that xarray.open_dataset(sweep.h5, engine="h5netcdf") gives
  // one variable per column indexed by case.
  f.dimension_scale("/table/case", "case");
  for (const auto& c : t.columns) {
    if (c.name != "case") f.attach_scale("/table/" + c.name, "/table/case");
    f.hard_link("/table/" + c.name, "/" + c.name);
  }
  f.commit();
}

void write_table(const Sweep& sweep, const Table& t) {
  write_file_atomic(sweep.out_dir() + "/sweep.csv", table_csv(t));
  write_table_h5(sweep, t, sweep.out_dir() + "/sweep.h5");
}

}  // namespace bs::sweep
