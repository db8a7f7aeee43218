// Timeline of a recorded run; see timeline.hpp.
#include "session/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace bs::ui {

Timeline::Timeline(double end, double frame_dt) : end_(end), dt_(frame_dt) {
  if (!std::isfinite(end) || !std::isfinite(frame_dt) || frame_dt <= 0 || end < 0)
    throw InputError("timeline: end " + std::to_string(end) + " s, frame step " +
                     std::to_string(frame_dt) + " s (need end >= 0 and a positive step)");
}

long Timeline::frame() const {
  return std::clamp(static_cast<long>(std::floor(t_ / dt_ + 1e-9)), 0L, frames() - 1);
}

long Timeline::frames() const {
  return static_cast<long>(std::floor(end_ / dt_ + 1e-9)) + 1;
}

void Timeline::play() {
  if (t_ >= end_) t_ = 0;
  playing_ = true;
}

void Timeline::set_speed(double s) {
  speed_ = std::isfinite(s) ? std::clamp(s, kMinSpeed, kMaxSpeed) : 1.0;
}

void Timeline::advance(double wall) {
  if (!playing_ || !(wall > 0)) return;
  t_ += wall * speed_;
  if (t_ >= end_) {
    t_ = end_;
    playing_ = false;
  }
}

void Timeline::seek(double t) {
  if (!std::isfinite(t)) return;
  const long k = std::lround(std::clamp(t, 0.0, end_) / dt_);
  t_ = std::min(end_, static_cast<double>(std::clamp(k, 0L, frames() - 1)) * dt_);
}

void Timeline::step(long n) {
  playing_ = false;
  const long k = std::clamp(frame() + n, 0L, frames() - 1);
  t_ = static_cast<double>(k) * dt_;
}

}  // namespace bs::ui
