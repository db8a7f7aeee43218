// `buoyscope simulate`: run a scenario, write timeseries.csv, summary.json and
// scenario.resolved.toml into the output folder.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "physics/analysis.hpp"
#include "physics/columns.hpp"
#include "physics/simulation.hpp"
#include "run/run.hpp"
#include "run/run_h5.hpp"
#include "run/summary.hpp"
#include "run/vtk_export.hpp"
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
      "                          drift, wave power per metre, capture width (m and ratio),\n"
      "                          energy balance; for an irregular sea its Hs, Tp, Te, power and\n"
      "                          repeat period\n"
      "  timeseries.columns.csv  name, unit and description of every column\n"
      "  run.h5                  HDF5: /timeseries/<column> (the CSV's columns) with units and\n"
      "                          description, /energy_balance per sample, /summary, the resolved\n"
      "                          scenario as the attribute `scenario` (--format hdf5 or both)\n"
      "  wave_components.csv     for an irregular sea: the components summed (a waves.file)\n"
      "  scenario.resolved.toml  every parameter; loading it reproduces the run exactly\n"
      "  frames.bsrec            with --record: the frame snapshots at render.fps\n"
      "  vtk/run.pvd, vtk/*.vtp  with --export vtk: the frames for ParaView\n"
      "  run.manifest            written last: every file above with its size and CRC-32\n"
      "A rerun into DIR removes the files of the earlier run it does not write again (and the\n"
      "videos and frames rendered from it). A run that diverges (a non-finite state) stops with\n"
      "exit 3 naming the time, the quantity and the likely parameter; its outputs up to then are\n"
      "kept and marked partial (summary.json \"status\": \"partial\", run.manifest). Ctrl-C\n"
      "(SIGINT) or SIGTERM stops at the next sample, writes every output up to it (summary.json\n"
      "\"status\": \"interrupted\" with the time reached, the manifest last) and exits 130.\n"
      "wave_elevation is the incident sea at the hull's current x, y (it moves with the hull).\n"
      "A mesh hull starts at the calm-water equilibrium unless initial.position is given.\n"
      "An analysis window too short to trust its mean is flagged (window_warning).\n"
      "A run estimated over 30 s (timed on its first samples: 1 s of wall time or 5 % of the\n"
      "run) and one with --record print first, on stderr, the estimated wall time and outputs:\n"
      "timeseries rows x columns, timeseries.csv's size (bytes a row measured), the bytes of\n"
      "run.h5's values before compression, frames.bsrec's frames x bytes a frame (measured).\n";
  return d;
}

// The line a long run (estimated over 30 s) or a recorded one prints first: its wall time from
// the timing of its first samples (WallEstimate) and the size of its outputs, the CSV's bytes
// per row measured on those samples (formatted as timeseries.csv does), the bytes of run.h5's
// values before compression and frames.bsrec's bytes per frame from the file written so far.
class RunEstimate {
 public:
  RunEstimate(run::Format format, bool record) : format_(format), record_(record) {}
  // Once the model is built: what the run will write. `recorded` gives the frames recorded so
  // far and the size of their file (empty without --record).
  void start(const Model& m, Progress* progress, double fps,
             std::function<std::pair<long, double>()> recorded = {}) {
    model_ = &m;
    progress_ = progress;
    fps_ = fps;
    recorded_ = std::move(recorded);
    estimate_ = std::make_unique<WallEstimate>(m.duration);
  }
  void add(const Sample& s) {
    if (done_ || !estimate_) return;
    for (const auto& c : sample_columns()) {
      char buf[40];
      csv_bytes_ += std::snprintf(buf, sizeof buf, "%.9g", c.get(s) + 0.0) + 1;  // , or \n
    }
    ++rows_;
    if (recorded_ && base_frames_ < 0) {  // the sizes after the first frame (it holds the mesh)
      const auto [have, bytes] = recorded_();
      if (have >= 2) base_frames_ = have, base_bytes_ = bytes;
    }
    if (!estimate_->update(s.t)) return;
    done_ = true;
    if (record_ || estimate_->total_s() > kLongRunS) progress_->message(line());
  }
  // The sink that hands it the samples (in RunOptions::sinks).
  run::SinkFactory sink() {
    struct Sink final : run::SampleSink {
      RunEstimate* e;
      explicit Sink(RunEstimate* est) : e(est) {}
      void add(const Sample& s) override { e->add(s); }
      void finish(const Model&, const RunAnalysis&) override {}
      std::vector<std::string> files() const override { return {}; }
    };
    return [this](const Model&, const std::string&) { return std::make_unique<Sink>(this); };
  }

 private:
  std::string line() const {
    const Model& m = *model_;
    const auto rows = static_cast<std::size_t>(std::floor(m.duration * m.output_rate + 1e-9)) + 1;
    const std::size_t cols = sample_columns().size();
    std::string l = "simulate: " + estimate_->text() + " for " + short_number(m.duration) +
                    " s simulated; outputs: timeseries " + std::to_string(rows) + " rows x " +
                    std::to_string(cols) + " columns (";
    if (format_ != run::Format::hdf5)
      l += "timeseries.csv about " + byte_size_text(csv_bytes_ / rows_ * rows) + " at " +
           short_number(std::round(csv_bytes_ / rows_)) + " bytes a row";
    if (format_ == run::Format::both) l += ", ";
    if (format_ != run::Format::csv)
      l += "run.h5 holding " +
           byte_size_text(8.0 * rows * (cols + run::RunH5::energy_datasets().size() + 1)) +
           " of values before compression";
    l += ")";
    if (recorded_) {
      const auto frames = static_cast<long>(std::floor(m.duration * fps_ + 1e-9)) + 1;
      const auto [have, bytes] = recorded_();
      l += ", frames.bsrec " + std::to_string(frames) + " frames";
      // Bytes a frame from the frames after the first (which holds the meshes) when there are
      // enough, else from all.
      const bool later = base_frames_ >= 2 && have - base_frames_ >= 2 && bytes > base_bytes_;
      const double per = later ? (bytes - base_bytes_) / static_cast<double>(have - base_frames_)
                               : bytes / std::max(1L, have);
      if (have >= 2 && bytes > 0)
        l += " x " + byte_size_text(per) + " (about " +
             byte_size_text(bytes + per * static_cast<double>(frames - have)) + ")";
    }
    return l;
  }

  run::Format format_;
  bool record_;
  const Model* model_ = nullptr;
  Progress* progress_ = nullptr;
  double fps_ = 0;
  std::function<std::pair<long, double>()> recorded_;
  std::unique_ptr<WallEstimate> estimate_;
  double csv_bytes_ = 0, base_bytes_ = 0;
  long rows_ = 0, base_frames_ = -1;
  bool done_ = false;
};

// A few lines of the summary for the terminal (the whole of it is summary.json, or stdout with
// --json); its warnings go to stderr with the others.
void print_brief(const std::string& json, const std::string& dir) {
  std::map<std::string, run::JsonScalar> v;
  for (auto& s : run::json_scalars(json, dir + "/summary.json")) v[s.key] = s;
  auto num = [&](const std::string& k) { return v.count(k) ? v[k].number : NAN; };
  auto txt = [&](const std::string& k) { return v.count(k) ? v[k].text : std::string("-"); };
  auto fmt = [](double x) {
    if (!std::isfinite(x)) return std::string("-");
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", x == 0 ? 0.0 : x);
    return std::string(b);
  };
  const double drift = num("drift_speed_m_s"), stokes = num("stokes_drift_m_s");
  std::cout << "model " << txt("hydro_model") << ", " << fmt(num("duration_s")) << " s; window "
            << fmt(num("window.t0_s")) << "-" << fmt(num("window.t1_s")) << " s\n";
  std::cout << "mean power " << fmt(num("mean_power_w")) << " W, capture width ratio "
            << fmt(num("capture_width_ratio")) << ", energy absorbed "
            << fmt(num("energy_absorbed_j")) << " J\n";
  std::cout << "drift " << fmt(drift) << " m/s";
  if (std::isfinite(drift) && stokes > 0) std::cout << " (" << fmt(drift / stokes) << " x Stokes)";
  std::cout << ", encounter " << fmt(num("encounter_frequency_hz")) << " Hz, pitch "
            << fmt(num("pitch_amplitude_rad")) << " rad, heave " << fmt(num("heave_amplitude_m"))
            << " m\n";
  std::cout << "energy balance error " << fmt(num("energy_balance.balance_error_j"))
            << " J (the whole summary: " << dir << "/summary.json, or --json)\n";
}

int run(Args& args) {
  auto sets = args.values("--set");
  const bool json = args.flag("--json");
  auto out = args.value("--out");
  auto duration = args.number("--duration", 0.0, 1e6);
  const bool record = args.flag("--record");  // render layer: frames.bsrec
  const run::Format format = run::parse_format(args.value("--format").value_or("both"), "--format");
  const ProgressMode pmode = progress_mode(args);
  const auto exports = args.values("--export");
  const auto export_rate = args.number("--export-rate", 1e-6, 1e5);
  std::string scenario = args.positional("SCENARIO");
  args.finish();

  Scenario params = load_scenario(scenario, sets);
  if (duration) params.set("solver.duration", *duration, "--duration");
  if (out) params.set("output.dir", *out, "--out");
  run::RunOptions opt;
  opt.format = format;
  for (const auto& e : exports) {
    if (e == "vtk")
      opt.sinks.push_back(run::vtk_sink(export_rate.value_or(0.0)));
    else
      throw InputError("--export " + e + ": unknown format (vtk)");
  }
  if (export_rate && exports.empty()) throw InputError("--export-rate needs --export vtk");
  std::unique_ptr<Progress> progress;
  RunEstimate estimate(format, record);
  opt.sinks.push_back(estimate.sink());
  auto note_start = [](const Model& m) {
    if (m.init_at_equilibrium)
      std::cerr << "buoyscope simulate: initial.position: calm-water equilibrium, z = "
                << short_number(m.init_position.z()) << " m\n";
  };
  opt.on_model = [&](const Model& m) {
    note_start(m);
    progress = std::make_unique<Progress>("simulate", m.duration, pmode);
    estimate.start(m, progress.get(), 0);
  };
  opt.progress = [&](double t) { progress->update(t); };
  // --record (render layer): the recorder advances with the same steps and samples and stores
  // the snapshot at every frame time k / render.fps on the way.
#ifdef HAVE_BUOYSCOPE_CAPTURE
  std::unique_ptr<capture::RunRecorder> recorder;
  opt.known_outputs = {capture::kRecordFile};  // a stale recording goes when not rewritten
  if (record) {
    opt.outputs = {capture::kRecordFile};
    opt.on_model = [&](const Model& m) {
      note_start(m);
      progress = std::make_unique<Progress>("simulate", m.duration, pmode);
      recorder = std::make_unique<capture::RunRecorder>(m.output_dir, params.real("render.fps"));
      estimate.start(m, progress.get(), recorder->fps(), [&] {
        std::error_code ec;
        const auto size = std::filesystem::file_size(recorder->path() + ".tmp", ec);
        return std::pair<long, double>(recorder->frames(), ec ? 0.0 : static_cast<double>(size));
      });
    };
    opt.advance = [&](Simulation& sim, double t_end, double rate,
                      const std::function<void(const Sample&)>& on_sample, bool include_start) {
      recorder->advance(sim, t_end, rate, on_sample, include_start);
    };
    opt.on_complete = [&] { recorder->finish(); };
    opt.on_partial = [&] { recorder->finish(true); };
  }
#else
  if (record) throw InputError("--record needs a build with the render layer");
#endif
  opt.interruptible = true;
  InterruptGuard guard;  // Ctrl-C: finish the step, keep the outputs up to it, exit 130
  const run::RunResult r = run::run_scenario(params, scenario, opt);
  if (r.interrupted) {
    progress->stop();
    std::cerr << "buoyscope simulate: interrupted at t = " << short_number(r.stopped_at_s)
              << " s of " << short_number(params.real("solver.duration")) << " s; the outputs up "
              << "to then are in " << r.dir
              << " (summary.json \"status\": \"interrupted\", run.manifest partial)\n";
    return kExitInterrupted;
  }
  progress->finish();
  if (json)
    std::cout << r.summary_json;
  else
    print_brief(r.summary_json, r.dir);
  for (const auto& w : r.warnings) std::cerr << "buoyscope simulate: warning: " << w << "\n";
  std::cerr << "wrote " << r.dir << "/"
            << (format == run::Format::csv    ? "timeseries.csv, timeseries.columns.csv"
                : format == run::Format::hdf5 ? "run.h5"
                                              : "timeseries.csv, timeseries.columns.csv, run.h5")
            << ", summary.json, scenario.resolved.toml";
  if (record) std::cerr << ", frames.bsrec";
  if (!exports.empty()) std::cerr << ", vtk/run.pvd";
  std::cerr << ", run.manifest\n";
  if (!r.removed.empty()) {
    std::cerr << "removed the earlier run's";
    for (const auto& f : r.removed) std::cerr << " " << f;
    std::cerr << "\n";
  }
  return 0;
}

Register reg(
    {"simulate",
     "run a scenario: time series, summary, resolved scenario",
     "SCENARIO.toml",
     description(),
     {set_option(),
      {"--out", "DIR", "output folder (overrides output.dir)"},
      {"--duration", "T", "simulated time in seconds (overrides solver.duration)"},
      {"--format", "F", "time-series files: csv (timeseries.csv), hdf5 (run.h5) or both (default)"},
      {"--record", "",
       "also store frames.bsrec: the frame snapshots at render.fps, so that `buoyscope "
       "render DIR` re-renders the run without simulating again"},
      {"--export", "FORMAT",
       "also write the frames for ParaView: vtk = RUN_DIR/vtk/*.vtp (hull, wetted panels "
       "with pressure, pendulum, free surface with elevation and source strength) and "
       "RUN_DIR/vtk/run.pvd (open it in ParaView)",
       true},
      {"--export-rate", "HZ",
       "frames per second of simulated time for --export (default output.rate_hz; a "
       "divisor of it: every n-th output sample)"},
      {"--json", "", "print the whole summary (summary.json) on stdout instead of a few lines"},
      progress_option()},
     run});

}  // namespace
}  // namespace bs::app
