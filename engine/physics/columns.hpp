// The time-series columns, written down once (docs/architecture.md "Adding an output format"):
// name, unit and meaning of every column of a run's samples, in order. timeseries.csv, its
// column description file, the HDF5 run file, Python's Simulation.timeseries() and the docs all
// read this table.
#pragma once

#include <string>
#include <vector>

#include "physics/simulation.hpp"

namespace bs {

struct Column {
  const char* name;
  const char* unit;         // SI; "" for dimensionless
  const char* description;  // what the value is, frame and sign conventions
  double (*get)(const Sample&);
};

// Every column, in file order.
const std::vector<Column>& sample_columns();
// "t,x,y,...": the CSV header.
std::string column_header();

}  // namespace bs
