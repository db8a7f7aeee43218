// One run of a scenario into its run directory; see run.hpp.
#include "run/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/json.hpp"
#include "core/run_files.hpp"
#include "physics/columns.hpp"
#include "run/run_h5.hpp"
#include "run/timeseries_csv.hpp"
#include "run/wave_components_csv.hpp"

namespace bs::run {

namespace {

// The state is checked after every step (Simulation::step); this catches a derived quantity that
// overflows from a finite state.
void check_finite(const Sample& s, const std::string& source) {
  for (const auto& c : sample_columns()) {
    const double v = c.get(s);
    if (!std::isfinite(v))
      throw ModelError(s.t,
                       source + ": the simulation diverged: " + c.name + " = " +
                           (std::isnan(v) ? "NaN"
                            : v > 0       ? "+Inf"
                                          : "-Inf"),
                       "likely parameter: solver.dt (try a smaller time step, or a larger "
                       "solver.steps_per_period)");
  }
}

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", x);
  return b;
}

// Thrown from the sample callback when an interrupt asked the run to stop.
struct Interrupted {};

}  // namespace

Format parse_format(const std::string& text, const std::string& option) {
  if (text == "csv") return Format::csv;
  if (text == "hdf5") return Format::hdf5;
  if (text == "both") return Format::both;
  throw InputError(option + " " + text + ": unknown format; allowed: csv, hdf5, both");
}

std::string format_name(Format f) {
  return f == Format::csv ? "csv" : f == Format::hdf5 ? "hdf5" : "both";
}

RunResult run_scenario(const Scenario& params, const std::string& source,
                       const RunOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  auto model = std::make_shared<const Model>(Model::build(params, source));
  RunResult result;
  result.dir = model->output_dir;
  make_dir(result.dir);
  std::vector<std::string> known = {"timeseries.csv", "run.h5", "summary.json",
                                    "scenario.resolved.toml"};
  known.insert(known.end(), options.known_outputs.begin(), options.known_outputs.end());
  RunFiles files(result.dir, kRunManifest, "simulate", known);
  files.also_stale(kRenderManifest);  // videos and frames drawn from the earlier run
  if (options.on_model) options.on_model(*model);

  Simulation sim(model);
  RunAnalysis analysis(*model, model->duration);
  analysis.set_load_parts(sim.load_parts());
  std::vector<std::unique_ptr<SampleSink>> sinks;
  if (options.format != Format::hdf5)
    sinks.push_back(std::make_unique<TimeseriesCsv>(result.dir + "/timeseries.csv"));
  if (options.format != Format::csv)
    sinks.push_back(std::make_unique<RunH5>(result.dir + "/run.h5", params.to_toml()));
  sinks.push_back(std::make_unique<WaveComponentsCsv>(result.dir + "/wave_components.csv"));
  for (const auto& make : options.sinks) sinks.push_back(make(*model, result.dir));
  for (auto& k : sinks) k->attach(sim);
  long samples = 0;
  double last_sample = 0;
  auto on_sample = [&](const Sample& s) {
    check_finite(s, source);
    for (auto& k : sinks) k->add(s);
    analysis.add(s);
    ++samples;
    last_sample = s.t;
    if (options.progress) options.progress(s.t);
    if (options.interruptible && interrupt_requested()) throw Interrupted{};
  };
  auto advance = [&](double t_end, bool include_start) {
    if (options.advance)
      options.advance(sim, t_end, model->output_rate, on_sample, include_start);
    else
      sim.advance_to(t_end, model->output_rate, on_sample, include_start);
  };
  // Commits every output (the sinks, the hooks' files, the summary, the resolved scenario), then
  // the manifest; removes what the earlier run left.
  auto commit = [&](const std::string& summary, const std::string& status,
                    const std::string& stopped) {
    for (auto& k : sinks) {
      k->finish(*model, analysis);
      for (const auto& f : k->files()) files.add(f);
    }
    for (const auto& f : options.outputs) files.add(f);
    write_file_atomic(result.dir + "/summary.json", summary);
    files.add("summary.json");
    params.write_file(result.dir + "/scenario.resolved.toml");
    files.add("scenario.resolved.toml");
    result.removed = files.commit(status, stopped);
  };
  const auto& win = analysis.window();
  Sample s0, s1;
  try {
    advance(win.t0, true);
    s0 = sim.sample_at(win.t0);
    advance(model->duration, false);
    s1 = sim.sample_at(model->duration);
  } catch (const Interrupted&) {
    // Keep the outputs up to the stop, marked interrupted; the caller exits 130.
    if (options.on_partial) options.on_partial();
    const std::string why =
        "interrupted at t = " + num(sim.time()) + " s of " + num(model->duration) + " s";
    const RunStop stop{"interrupted", why, sim.time(), samples, last_sample};
    commit(analysis.json(&stop), "partial", why);
    result.interrupted = true;
    result.stopped_at_s = sim.time();
    result.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    return result;
  } catch (const ModelError& e) {
    // Keep the outputs up to the stop, marked partial; the error stays the ModelError.
    try {
      if (options.on_partial) options.on_partial();
      const RunStop stop{"partial", e.what(), sim.time(), samples, last_sample};
      commit(analysis.json(&stop), "partial", e.what());
    } catch (const InputError& w) {
      throw ModelError(std::string(e.what()) +
                       "; the outputs up to then could not be kept: " + w.what());
    }
    throw ModelError(std::string(e.what()) + "; the outputs up to then are in " + result.dir +
                     ", marked partial");
  }
  analysis.set_window_ends(s0, s1);
  if (options.on_complete) options.on_complete();
  result.summary_json = analysis.json();
  if (!win.warning.empty()) result.warnings.push_back(win.warning);
  if (const std::string w = analysis.energy_warning(); !w.empty()) result.warnings.push_back(w);
  if (const std::string w = analysis.step_warning(); !w.empty()) result.warnings.push_back(w);
  if (const std::string w = analysis.coefficient_warning(); !w.empty())
    result.warnings.push_back(w);
  commit(result.summary_json, "complete", "");
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

RunResult write_computed_run(const Scenario& params, const Model& model,
                             const std::vector<Sample>& samples,
                             const std::vector<LoadPart>& load_parts, const std::string& dir,
                             const std::string& producer, const Json& extra,
                             const RunOptions& options) {
  if (samples.empty()) throw InputError(dir + ": nothing computed yet to save");
  const auto t_start = std::chrono::steady_clock::now();
  RunResult result;
  result.dir = dir;
  make_dir(dir);
  std::vector<std::string> known = {"timeseries.csv", "run.h5", "summary.json",
                                    "scenario.resolved.toml"};
  known.insert(known.end(), options.known_outputs.begin(), options.known_outputs.end());
  RunFiles files(dir, kRunManifest, producer, known);
  files.also_stale(kRenderManifest);
  const double T = samples.back().t;
  RunAnalysis analysis(model, T);
  analysis.set_load_parts(load_parts);
  std::vector<std::unique_ptr<SampleSink>> sinks;
  if (options.format != Format::hdf5)
    sinks.push_back(std::make_unique<TimeseriesCsv>(dir + "/timeseries.csv"));
  if (options.format != Format::csv)
    sinks.push_back(std::make_unique<RunH5>(dir + "/run.h5", params.to_toml()));
  sinks.push_back(std::make_unique<WaveComponentsCsv>(dir + "/wave_components.csv"));
  for (const auto& make : options.sinks) sinks.push_back(make(model, dir));
  for (const auto& x : samples) {
    check_finite(x, dir);
    for (auto& k : sinks) k->add(x);
    analysis.add(x);
  }
  // Window ends between the recorded samples (a computed run keeps no solver state).
  const double t0 = analysis.window().t0;
  const Sample s0 = interpolate_samples(samples, t0);
  analysis.set_window_ends(s0, samples.back(), "interpolated");
  if (options.on_complete) options.on_complete();
  Json summary = analysis.summary();
  for (const auto& [key, value] : extra.items()) summary[key] = value;
  result.summary_json = json_document(summary);
  if (!analysis.window().warning.empty()) result.warnings.push_back(analysis.window().warning);
  if (const std::string w = analysis.energy_warning(); !w.empty()) result.warnings.push_back(w);
  if (const std::string w = analysis.step_warning(); !w.empty()) result.warnings.push_back(w);
  if (const std::string w = analysis.coefficient_warning(); !w.empty())
    result.warnings.push_back(w);
  for (auto& k : sinks) {
    k->finish(model, analysis);
    for (const auto& f : k->files()) files.add(f);
  }
  for (const auto& f : options.outputs) files.add(f);
  write_file_atomic(dir + "/summary.json", result.summary_json);
  files.add("summary.json");
  params.write_file(dir + "/scenario.resolved.toml");
  files.add("scenario.resolved.toml");
  result.removed = files.commit("complete", "");
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

}  // namespace bs::run
