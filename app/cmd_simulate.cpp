// `buoyscope simulate`: run a scenario, write timeseries.csv, summary.json and
// scenario.resolved.toml into the output folder.
#include <cmath>
#include <iostream>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "physics/analysis.hpp"
#include "physics/columns.hpp"
#include "physics/simulation.hpp"
#include "run_io.hpp"
#ifdef HAVE_BUOYSCOPE_CAPTURE
#include "capture/run_record.hpp"  // --record
#endif

namespace bs::app {
namespace {

std::string description() {
  std::string d =
      "Simulates the scenario and writes into DIR (default: output.dir of the scenario):\n"
      "  timeseries.csv          one row per sample at exact multiples of 1/output.rate_hz;\n"
      "                          ";
  std::string cols = "columns (unit):";
  for (const auto& c : sample_columns())
    cols += std::string(" ") + c.name + (*c.unit ? std::string(" (") + c.unit + ")" : "");
  d += wrap(cols, 100, 26);
  d +=
      "\n"
      "  summary.json            mean power (and the window used), energy absorbed, drift speed,\n"
      "                          pitch/heave amplitude, encounter frequency, Stokes drift, tracer\n"
      "                          drift, wave power per metre, capture-width ratio, energy balance\n"
      "  scenario.resolved.toml  every parameter; loading it reproduces the run exactly\n"
      "  frames.bsrec            with --record: the frame snapshots at render.fps\n";
  return d;
}

int run(Args& args) {
  auto sets = args.values("--set");
  auto out = args.value("--out");
  auto duration = args.number("--duration", 0.0, 1e6);
  const bool record = args.flag("--record");  // render layer: frames.bsrec
  std::string scenario = args.positional("SCENARIO");
  args.finish();

  Scenario params = load_scenario(scenario, sets);
  if (duration) params.set("solver.duration", *duration, "--duration");
  if (out) params.set("output.dir", *out, "--out");
  auto model = std::make_shared<const Model>(Model::build(params, scenario));
  const std::string dir = model->output_dir;
  make_dir(dir);

  Simulation sim(model);
  RunAnalysis analysis(*model, model->duration);
  TimeseriesWriter ts(dir + "/timeseries.csv");
  Progress progress("simulate", model->duration);
  auto on_sample = [&](const Sample& s) {
    if (!std::isfinite(s.position.squaredNorm() + s.q.coeffs().squaredNorm() + s.eta7_dot +
                       s.energy_absorbed))
      throw ModelError(s.t, scenario + ": the simulation diverged (non-finite state)",
                       "try a smaller time step (solver.dt, or a larger solver.steps_per_period)");
    ts.write(s);
    analysis.add(s);
    progress.update(s.t);
  };
  // --record (render layer): the recorder advances with the same steps and samples and stores
  // the snapshot at every frame time k / render.fps on the way.
#ifdef HAVE_BUOYSCOPE_CAPTURE
  std::unique_ptr<capture::RunRecorder> recorder;
  if (record) recorder = std::make_unique<capture::RunRecorder>(dir, params.real("render.fps"));
#else
  if (record) throw InputError("--record needs a build with the render layer");
#endif
  auto advance = [&](double t_end, bool include_start) {
#ifdef HAVE_BUOYSCOPE_CAPTURE
    if (recorder)
      return recorder->advance(sim, t_end, model->output_rate, on_sample, include_start);
#endif
    sim.advance_to(t_end, model->output_rate, on_sample, include_start);
  };
  const auto& win = analysis.window();
  advance(win.t0, true);
  const Sample s0 = sim.sample_at(win.t0);
  advance(model->duration, false);
  const Sample s1 = sim.sample_at(model->duration);
  analysis.set_window_ends(s0, s1);
  progress.finish();
  ts.finish();
#ifdef HAVE_BUOYSCOPE_CAPTURE
  if (recorder) recorder->finish();
#endif
  write_file_atomic(dir + "/summary.json", analysis.json());
  params.write_file(dir + "/scenario.resolved.toml");
  std::cout << analysis.json();
  std::cerr << "wrote " << dir << "/timeseries.csv, summary.json, scenario.resolved.toml\n";
  return 0;
}

Register reg({"simulate",
              "run a scenario: time series, summary, resolved scenario",
              "SCENARIO.toml",
              description(),
              {set_option(),
               {"--out", "DIR", "output folder (overrides output.dir)"},
               {"--duration", "T", "simulated time in seconds (overrides solver.duration)"},
               {"--record", "",
                "also store frames.bsrec: the frame snapshots at render.fps, so that `buoyscope "
                "render DIR` re-renders the run without simulating again"}},
              run});

}  // namespace
}  // namespace bs::app
