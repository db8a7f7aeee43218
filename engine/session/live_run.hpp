// A live scenario computed on a worker thread ahead of the explorer's display. The worker owns
// its Simulation and publishes, into a store the display reads under a lock, every output sample
// (at output.rate_hz) and one frame per k / fps: the render snapshot at exactly t = k / fps (what
// `simulate --record` stores) with the solver State the run had when that frame was taken (the
// first step boundary at or after it). The display reads plain copies (FrameSnapshot, Sample);
// it never touches the worker's Simulation. GL-free.
//   - The worker computes while its next frame time is at most the horizon (display time plus
//     the look-ahead, set_horizon) and then waits; it stops at a ModelError (error()).
//   - restart(model): a reset-type change; everything computed is dropped, the run starts again
//     at t = 0 with the new Model.
//   - change(model, t): a live change at display time t: the run keeps what it computed up to the
//     State of the frame shown at t (its step boundary ts >= t), drops everything after ts and
//     continues from that State with the new Model (Simulation::adopt_state). This is exactly
//     a synchronous Session that advanced to t and then got the change
//     (tests/session/live_run_test).
// The samples and frames are the same, bit for bit, as a synchronous run with the same changes
// at the same times: the worker takes the same solver steps (advance_to never shortens a step).
#pragma once

#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "physics/model.hpp"
#include "physics/simulation.hpp"

namespace bs::ui {

struct LiveFrame {
  FrameSnapshot snap;  // at exactly t = k / fps
  Sample sample;       // at exactly t = k / fps
  State state;  // the run's State when the frame was taken (state.t >= snap.t, within rounding)
};

class LiveRun {
 public:
  // fps: frames per second of simulated time (render.fps); ahead_s: how far the worker may run
  // ahead of the display (simulated seconds). Starts the worker at once.
  LiveRun(std::shared_ptr<const Model> model, double fps, double ahead_s);
  ~LiveRun();  // stops the worker and waits for it (at most one solver step)
  LiveRun(const LiveRun&) = delete;
  LiveRun& operator=(const LiveRun&) = delete;

  double fps() const { return fps_; }
  double ahead() const { return ahead_; }
  // The display's time: the worker computes up to t + ahead() (or further when asked by
  // wait_for). Never lowers the horizon below what was asked for.
  void set_horizon(double t);

  void restart(std::shared_ptr<const Model> model);
  // Returns the time ts at which the new model takes over (the frame's step boundary). Before
  // the first frame it is a restart (returns 0).
  double change(std::shared_ptr<const Model> model, double t);

  // Time of the last computed frame (-1 before the first) and how many frames there are.
  double computed() const;
  long frames() const;
  // The frame shown at time t: the last one at or before it (clamped to the computed ones).
  // False before the first frame.
  bool frame_at(double t, LiveFrame& out) const;
  // Samples with t0 < t <= t1 appended to out (t0 < 0 includes t = 0).
  void samples_between(double t0, double t1, std::vector<Sample>& out) const;
  // Copies of everything computed so far (Save recording).
  std::vector<Sample> all_samples() const;
  std::vector<FrameSnapshot> all_frames() const;
  // Counts restarts (each one drops what was computed).
  int generation() const;
  // Why the worker stopped ("" while it runs or waits): a ModelError's message.
  std::string error() const;
  // Rethrows what stopped the worker (InputError, ModelError, ...); nothing when it did not stop.
  void rethrow_error() const;
  // The force-budget parts of the worker's Simulation (empty before it started).
  std::vector<LoadPart> load_parts() const;
  // Blocks until a frame at or after t exists, the worker stopped with an error, or timeout_s
  // passed; raises the horizon to t first. True when the frame exists.
  bool wait_for(double t, double timeout_s = 600) const;

 private:
  struct Start {
    std::shared_ptr<const Model> model;
    bool adopt = false;  // continue from `from` (a live change); else a fresh run at t = 0
    State from;
    long next_frame = 0;
  };
  void launch(Start s);
  void stop();
  void work(Start s);
  long index_at(double t) const;  // caller holds m_

  double fps_, ahead_;
  mutable std::mutex m_;
  mutable std::condition_variable wake_;  // the worker: the horizon moved, or stop
  mutable std::condition_variable done_;  // waiters: a frame was published or the worker stopped
  bool stop_ = false;
  mutable double horizon_ = 0;
  std::vector<LiveFrame> frames_;
  std::vector<Sample> samples_;
  std::string error_;
  std::exception_ptr failure_;
  std::vector<LoadPart> parts_;
  bool running_ = false;
  int generation_ = 0;
  std::thread thread_;
};

}  // namespace bs::ui
