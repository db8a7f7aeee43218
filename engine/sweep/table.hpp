// The table of a sweep: one row per case, in case order, with the columns
//   case, status ("done" | "failed" | "pending"), each axis key and each perturbed key under its
//   own name, replica (with perturbations), every scalar of summary.json under its own name
//   (nested objects joined with '.': window.t0_s), error (the message of a failed case)
// written as OUT/sweep.csv (numbers as in summary.json, empty where a case has none) and
// OUT/sweep.h5 (/table/<column>: float64, NaN where a case has none, or UTF-8 strings; each with
// units and description; the sweep file's text and the column order as attributes of /). Both
// files are written atomically.
#pragma once

#include <string>
#include <vector>

#include "sweep/case_run.hpp"
#include "sweep/cases.hpp"

namespace bs::sweep {

struct TableColumn {
  std::string name, units, description;
  bool numeric = false;
  std::vector<std::string> text;  // the CSV field of each row
  std::vector<double> number;     // numeric columns: the value (NaN when empty)
};

struct Table {
  std::vector<TableColumn> columns;
  std::size_t rows = 0;
};

// `records` holds one record per case of `sweep`, in case order.
Table make_table(const Sweep& sweep, const std::vector<CaseRecord>& records);
std::string table_csv(const Table& t);
void write_table_h5(const Sweep& sweep, const Table& t, const std::string& path);
// OUT/sweep.csv and OUT/sweep.h5.
void write_table(const Sweep& sweep, const Table& t);

}  // namespace bs::sweep
