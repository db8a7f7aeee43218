// The timeline of a recorded run in the explorer (`buoyscope explore RUN_DIR ...`): the displayed
// time, play/pause, speed and scrub/step on the recording's frame grid t = k / fps. GL-free.
//   - advance(wall): while playing, t grows by wall x speed; at the end it stops there (paused).
//   - seek(t): any time in [0, end], snapped to the nearest frame time (what is drawn).
//   - step(n): n frames forward (back when n < 0), pausing.
//   - play() at the end starts again from 0.
#pragma once

namespace bs::ui {

class Timeline {
 public:
  static constexpr double kMinSpeed = 0.1, kMaxSpeed = 10.0;

  // end: time of the last frame; frame_dt: 1 / fps of the recording. InputError when either is
  // not finite or frame_dt <= 0 or end < 0.
  Timeline(double end, double frame_dt);

  double time() const { return t_; }
  double end() const { return end_; }
  double frame_dt() const { return dt_; }
  long frame() const;   // the frame shown at time(): the last one at or before it
  long frames() const;  // number of frames, frame() in [0, frames() - 1]
  double frame_time() const { return static_cast<double>(frame()) * dt_; }

  bool playing() const { return playing_; }
  void play();
  void pause() { playing_ = false; }
  void toggle() { playing_ ? pause() : play(); }

  double speed() const { return speed_; }
  void set_speed(double s);  // clamped to [kMinSpeed, kMaxSpeed]

  void advance(double wall_seconds);
  void seek(double t);
  void step(long n);

 private:
  double end_, dt_;
  double t_ = 0;
  double speed_ = 1;
  bool playing_ = false;
};

}  // namespace bs::ui
