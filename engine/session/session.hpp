// An explorer session: the current Scenario, the immutable Model built from it and the running
// Simulation, with one rule per parameter for what a change does (docs/architecture.md
// "Explorer session"). The ImGui panel, the Python module and headless scripts all change a run
// through Session::set, so the window, scripts and `--set` agree exactly.
//   Live  - pto.* and external.*: a new Model is built and the run continues from the current
//           State (pose, velocities, pendulum, energy integrals; multistep history restarted,
//           clutch stick/slip re-evaluated for the new torque). At t = 0 this is a plain restart.
//   Reset - everything else (waves.*, pendulum.*, hull.*, hydro.*, initial.*, solver.*, ...):
//           the run restarts at t = 0 with the new value (the wave ramp starts again). A wave
//           frequency change resets because the Model, the time step (T / steps_per_period) and
//           the wave field are immutable per run; a reset is exact and reproducible.
//   View  - render.* and output.dir: no effect on the simulation.
// Synchronous by default (scripts, tests: step/advance_to compute on the caller's thread). The
// explorer window calls run_on_worker(): the simulation then runs on a worker thread ahead of the
// display (session/live_run.hpp) and the session shows the computed run at a display time: time()
// is the shown frame's time, samples() the samples up to it, show() moves it (scrub back, play what
// is computed, wait at the edge), advance_to/step wait for the worker; a reset-type change
// restarts the worker, a live change applies at the shown frame (its solver step boundary) and
// drops what was computed after it. The results are those of the synchronous session.
// GL-free and Python-free.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "physics/model.hpp"
#include "physics/simulation.hpp"
#include "session/live_run.hpp"

namespace bs::ui {

enum class Apply { Live, Reset, View };
Apply apply_mode(const std::string& key);
const char* apply_name(Apply a);  // "live" | "reset" | "view"

struct Change {
  double t = 0;  // simulation time when applied (0 after a reset)
  std::string key, value;
  Apply apply = Apply::Reset;
};

// Numbers shown live: over the last whole wave periods (at most `max_periods`) since the last
// reset or live change, after the wave ramp. NaN until one full period is available.
struct LiveSummary {
  double t0 = 0, t1 = 0;
  int periods = 0;
  double mean_power = NAN, drift_speed = NAN, capture_width_ratio = NAN;
  double pitch_amplitude = NAN, heave_amplitude = NAN;
  double wave_power_per_metre = 0;
};

class Session {
 public:
  // Throws InputError when the scenario does not build a Model.
  explicit Session(Scenario params, std::string source = "scenario");

  const Scenario& params() const { return params_; }
  const std::string& source() const { return source_; }
  std::shared_ptr<const Model> model_ptr() const { return model_; }
  const Model& model() const { return *model_; }
  // The synchronous session's simulation (std::logic_error on the worker: use dt(), state(),
  // snapshot_at()).
  Simulation& sim();
  const Simulation& sim() const;
  double time() const { return live_ ? shown_ : sim_->time(); }
  double dt() const { return model_->dt; }
  // The solver State at time() (on the worker: the shown frame's State, its step boundary).
  State state() const;
  // The render snapshot at t inside the last solver step (on the worker: the frame shown at t).
  FrameSnapshot snapshot_at(double t) const;

  // Runs the simulation on a worker thread from now on (a fresh run at t = 0), frames at
  // render.fps, at most ahead_s simulated seconds ahead of the display.
  void run_on_worker(double ahead_s);
  const LiveRun* live() const { return live_.get(); }
  // Worker: shows the frame at t (clamped to [0, computed], snapped to the frame before it);
  // returns the time shown. Synchronous: no effect, returns time().
  double show(double t);
  // Counts resets (a reset clears the recorded samples).
  int generation() const { return generation_; }

  // Change one parameter with its apply rule. An invalid value (range, type, cross-parameter
  // rule) throws InputError and changes nothing.
  Apply set(const std::string& key, const ParamValue& v, const std::string& origin = "panel");
  // `key=value` in --set syntax.
  Apply apply_override(const std::string& assignment);
  // Restart at t = 0 with the current parameters.
  void reset();

  // Advance; samples at exact multiples of 1 / output.rate_hz are recorded (t = 0 included).
  // On the worker: step shows n frames later, advance_to waits for the worker and shows t
  // (ModelError when the worker stopped before t).
  void step(int n = 1);
  void advance_to(double t_end);
  // Like advance_to, but also captures the exact states at the ends of the analysis window of a
  // run of length t_end (as `buoyscope simulate` does), so summary_json() equals the CLI's.
  void run_to(double t_end);

  const std::vector<Sample>& samples() const { return samples_; }
  const std::vector<Change>& changes() const { return changes_; }
  Sample sample_now() const;
  FrameSnapshot snapshot() const;

  // RunAnalysis summary of the run so far (duration = time()). Exact window ends when the last
  // run_to() reached time() with the window start still ahead; otherwise linearly interpolated
  // between recorded samples ("window_ends": "interpolated" in the JSON).
  std::string summary_json() const;
  LiveSummary live_summary(int max_periods = 5) const;

  // Called after every recorded sample (plots, scripts).
  std::function<void(const Sample&)> on_sample;

 private:
  void rebuild(bool live);
  void rebuild_on_worker(bool live);
  void show_samples(double t);
  void record(const Sample& s);
  void flush_pending();
  Scenario params_;
  std::string source_;
  std::shared_ptr<const Model> model_;
  std::unique_ptr<Simulation> sim_;  // null on the worker
  std::unique_ptr<LiveRun> live_;
  double shown_ = 0;  // on the worker: the time shown
  std::vector<Sample> samples_;
  std::vector<Change> changes_;
  bool started_ = false;
  int generation_ = 0;
  double segment_start_ = 0;  // time of the last reset or live change
  struct Ends {
    bool valid = false;
    double t1 = -1;
    Sample s0, s1;
  } ends_;
};

}  // namespace bs::ui
