// One run of a scenario into a run directory, as `buoyscope simulate` does it and as every sweep
// case does it: the simulation to solver.duration with samples at exact multiples of
// 1/output.rate_hz, every sample handed to the output sinks, the exact states at the analysis
// window's ends, then summary.json and scenario.resolved.toml, and last run.manifest (every file
// with its size and CRC-32, core/run_files.hpp). Files appear only when complete
// (core/atomic_file.hpp): a failed run leaves the earlier outputs of the folder as they were. A
// rerun removes the earlier run's files it does not write again (and the renders made from it),
// so the folder holds one run. A run that stops with a ModelError (a non-finite state) keeps its
// outputs up to the stop, marked partial (summary.json "status": "partial", the manifest's status),
// then rethrows.
// Output formats are sinks (docs/architecture.md "Adding an output format"): timeseries.csv
// (run/timeseries_csv.hpp) and run.h5 (run/run_h5.hpp), chosen by RunOptions::format.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/json_fwd.hpp"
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
  // Also called when the run stopped early (ModelError): the samples up to then.
  virtual void finish(const Model& model, const RunAnalysis& analysis) = 0;
  // The names (inside the run folder) of the files finish() commits: listed in run.manifest.
  virtual std::vector<std::string> files() const = 0;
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

// The time-series formats of a run: timeseries.csv, run.h5 or both (`simulate --format`).
enum class Format { csv, hdf5, both };
// "csv" | "hdf5" | "both"; InputError naming `option` and the choices otherwise.
Format parse_format(const std::string& text, const std::string& option);
std::string format_name(Format f);

struct RunOptions {
  Format format = Format::both;
  std::vector<SinkFactory> sinks;              // besides those of `format`
  Advance advance;                             // empty: Simulation::advance_to
  std::function<void(double t)> progress;      // after every sample (may be empty)
  std::function<void(const Model&)> on_model;  // once the model is built (e.g. a recorder)
  std::function<void()> on_complete;           // the run finished, before the summary is written
  std::function<void()>
      on_partial;  // the run stopped (ModelError, interrupt): keep what was recorded
  // Stop at the next sample once SIGINT/SIGTERM asked to (core/interrupt.hpp, a guard installed
  // by the caller): the outputs up to then are written, summary.json "status": "interrupted".
  bool interruptible = false;
  std::vector<std::string> outputs;        // files the hooks above write this time (run.manifest)
  std::vector<std::string> known_outputs;  // files the hooks may write (stale when not rewritten)
};

struct RunResult {
  std::string dir;
  std::string summary_json;
  std::vector<std::string> warnings;  // e.g. an analysis window too short to trust its mean
  double wall_s = 0;
  std::vector<std::string> removed;  // files of the earlier run in the folder, removed as stale
  bool interrupted = false;          // stopped by an interrupt (RunOptions::interruptible)
  double stopped_at_s = 0;           // the simulated time reached then
};

// Runs `params` (source: the scenario path, for messages and relative mesh files) into
// output.dir. Throws InputError for bad input, ModelError when the run diverges.
RunResult run_scenario(const Scenario& params, const std::string& source,
                       const RunOptions& options = {});

// A run computed elsewhere (the explorer's live run, on its worker) written as a run directory
// like run_scenario writes one: `samples` (in time order from t = 0, what the run emitted)
// through the same sinks into `dir`, then summary.json (the analysis over [0, last sample]; the
// window ends interpolated between the samples, "window_ends": "interpolated", then the members
// of the object `extra`, e.g. "explorer_changes"), scenario.resolved.toml (`params`) and
// run.manifest (producer `producer`); options.on_complete writes the hooks' files (options.outputs,
// e.g. frames.bsrec). An earlier run in `dir` is replaced as by a rerun. InputError when no sample.
RunResult write_computed_run(const Scenario& params, const Model& model,
                             const std::vector<Sample>& samples,
                             const std::vector<LoadPart>& load_parts, const std::string& dir,
                             const std::string& producer, const Json& extra,
                             const RunOptions& options = {});

}  // namespace bs::run
