// The run summary's keys, written down once (docs/architecture.md "Adding a summary key"): key,
// unit, meaning and how the value is obtained, in file order. summary.json
// (RunAnalysis::summary), the HDF5 run file's /summary and the sweep table's units and
// descriptions all read this table.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/json_fwd.hpp"
#include "physics/analysis.hpp"

namespace bs {

// What a key's value is read from: the run's analysis, how the run stopped (null for a run that
// completed) and, for a "*" key, the index of its load part.
struct SummaryOf {
  const RunAnalysis& run;
  const RunStop* stop;
  std::size_t part;
};

struct SummaryKey {
  // The summaries that carry the key: a completed run's, a stopped run's, both.
  enum In { complete, stopped, both };
  const char* key;          // nested objects joined with '.'; "*" stands for each load part
  const char* unit;         // SI; "" for dimensionless numbers, text and flags
  const char* description;  // what the value is; "*" stands for the load part's name
  In in;
  // The value; a discarded Json when this run's summary has no such key. Null for a key that
  // the layer writing the file adds (explorer_changes: ui/save_run).
  Json (*get)(const SummaryOf&);
};

// Every key, in file order.
const std::vector<SummaryKey>& summary_keys();
// The summary of `run`, stopped early when `stop` is not null: every key that has a value, in
// table order, nested objects for the dotted keys.
Json make_summary(const RunAnalysis& run, const RunStop* stop);
// The entry of a key as summary.json's scalars are named ("load_means.parts.drag.x_n",
// "initial_position_m[2]"); null when the table has none.
const SummaryKey* find_summary_key(const std::string& key);
// The unit of a key ("" when the table has none): "W" for mean_power_w.
std::string summary_unit(const std::string& key);
// What a key is (the load part's name put in); "summary.json: KEY" when the table has none.
std::string summary_description(const std::string& key);

}  // namespace bs
