// One run of a scenario into a run directory, as `buoyscope simulate` does it and as every sweep
// case does it: the simulation to solver.duration with samples at exact multiples of
// 1/output.rate_hz, every sample handed to the output sinks, the exact states at the analysis
// window's ends, then summary.json and scenario.resolved.toml. Files appear only when complete
// (core/atomic_file.hpp): a failed run leaves the earlier outputs of the folder as they were.
// Output formats are sinks (docs/architecture.md "Adding an output format"): timeseries.csv is
// one (run/timeseries_csv.hpp).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "physics/analysis.hpp"
#include "physics/simulation.hpp"

namespace bs::run {

// Where a run's samples go. add() for every sample in time order; finish() once the run is
// complete (commit the files); destroyed without finish(), a sink leaves nothing under a final
// name.
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual void add(const Sample& s) = 0;
  virtual void finish(const Model& model, const RunAnalysis& analysis) = 0;
  // The run's simulation, before the first sample: a frame format takes
  // sim.snapshot_at(sample.t) in add() (the sample time lies inside the last step then).
  virtual void attach(const Simulation& /*sim*/) {}
};

// Makes a sink for a run in `dir`.
using SinkFactory =
    std::function<std::unique_ptr<SampleSink>(const Model&, const std::string& dir)>;

// Advances a simulation to t_end, emitting samples; the default is Simulation::advance_to, a
// recorder (`simulate --record`) wraps it to see every step.
using Advance =
    std::function<void(Simulation& sim, double t_end, double rate,
                       const std::function<void(const Sample&)>& on_sample, bool include_start)>;

struct RunOptions {
  std::vector<SinkFactory> sinks;              // besides timeseries.csv
  Advance advance;                             // empty: Simulation::advance_to
  std::function<void(double t)> progress;      // after every sample (may be empty)
  std::function<void(const Model&)> on_model;  // once the model is built (e.g. a recorder)
  std::function<void()> on_complete;           // the run finished, before the summary is written
};

struct RunResult {
  std::string dir;
  std::string summary_json;
  std::vector<std::string> warnings;  // e.g. an analysis window too short to trust its mean
  double wall_s = 0;
};

// Runs `params` (source: the scenario path, for messages and relative mesh files) into
// output.dir. Throws InputError for bad input, ModelError when the run diverges.
RunResult run_scenario(const Scenario& params, const std::string& source,
                       const RunOptions& options = {});

}  // namespace bs::run
