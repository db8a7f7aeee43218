// One run of a scenario into its run directory; see run.hpp.
#include "run/run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "run/timeseries_csv.hpp"
#include "run/wave_components_csv.hpp"

namespace bs::run {

namespace {

void make_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(dir + ": cannot create output folder (" + ec.message() + ")");
}

void check_finite(const Sample& s, const std::string& source) {
  if (!std::isfinite(s.position.squaredNorm() + s.q.coeffs().squaredNorm() + s.eta7_dot +
                     s.energy_absorbed))
    throw ModelError(s.t, source + ": the simulation diverged (non-finite state)",
                     "try a smaller time step (solver.dt, or a larger solver.steps_per_period)");
}

}  // namespace

RunResult run_scenario(const Scenario& params, const std::string& source,
                       const RunOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  auto model = std::make_shared<const Model>(Model::build(params, source));
  RunResult result;
  result.dir = model->output_dir;
  make_dir(result.dir);
  if (options.on_model) options.on_model(*model);

  Simulation sim(model);
  RunAnalysis analysis(*model, model->duration);
  analysis.set_load_parts(sim.load_parts());
  std::vector<std::unique_ptr<SampleSink>> sinks;
  sinks.push_back(std::make_unique<TimeseriesCsv>(result.dir + "/timeseries.csv"));
  sinks.push_back(std::make_unique<WaveComponentsCsv>(result.dir + "/wave_components.csv"));
  for (const auto& make : options.sinks) sinks.push_back(make(*model, result.dir));
  for (auto& k : sinks) k->attach(sim);
  auto on_sample = [&](const Sample& s) {
    check_finite(s, source);
    for (auto& k : sinks) k->add(s);
    analysis.add(s);
    if (options.progress) options.progress(s.t);
  };
  auto advance = [&](double t_end, bool include_start) {
    if (options.advance)
      options.advance(sim, t_end, model->output_rate, on_sample, include_start);
    else
      sim.advance_to(t_end, model->output_rate, on_sample, include_start);
  };
  const auto& win = analysis.window();
  advance(win.t0, true);
  const Sample s0 = sim.sample_at(win.t0);
  advance(model->duration, false);
  const Sample s1 = sim.sample_at(model->duration);
  analysis.set_window_ends(s0, s1);
  if (options.on_complete) options.on_complete();
  for (auto& k : sinks) k->finish(*model, analysis);
  result.summary_json = analysis.json();
  if (!win.warning.empty()) result.warnings.push_back(win.warning);
  write_file_atomic(result.dir + "/summary.json", result.summary_json);
  params.write_file(result.dir + "/scenario.resolved.toml");
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

}  // namespace bs::run
