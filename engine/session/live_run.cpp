// A live run on a worker thread; see live_run.hpp.
#include "session/live_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"

namespace bs::ui {

LiveRun::LiveRun(std::shared_ptr<const Model> model, double fps, double ahead_s)
    : fps_(fps), ahead_(ahead_s), horizon_(ahead_s) {
  if (!(fps > 0) || !std::isfinite(fps) || !(ahead_s > 0) || !std::isfinite(ahead_s))
    throw InputError("live run: frames per second " + std::to_string(fps) + " and look-ahead " +
                     std::to_string(ahead_s) + " s must be positive");
  launch({std::move(model), false, {}, 0});
}

LiveRun::~LiveRun() {
  stop();
}

void LiveRun::launch(Start s) {
  std::lock_guard l(m_);
  stop_ = false;
  running_ = true;
  thread_ = std::thread(&LiveRun::work, this, std::move(s));
}

void LiveRun::stop() {
  {
    std::lock_guard l(m_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard l(m_);
  running_ = false;
}

// The worker: one frame at a time (the steps up to k / fps, the samples on the way, the samples
// up to the step boundary reached, the snapshot at k / fps), published under the lock; waits
// while the next frame is beyond the horizon.
void LiveRun::work(Start s) {
  try {
    Simulation sim(s.model);
    bool first = true;
    if (s.adopt) {
      sim.adopt_state(s.from);
      first = false;
    }
    {
      std::lock_guard l(m_);
      parts_ = sim.load_parts();
    }
    const double rate = s.model->output_rate;
    std::vector<Sample> got;
    const auto keep = [&got](const Sample& x) { got.push_back(x); };
    for (long k = s.next_frame;; ++k) {
      const double tk = static_cast<double>(k) / fps_;
      {
        std::unique_lock l(m_);
        wake_.wait(l, [&] { return stop_ || tk <= horizon_; });
        if (stop_) return;
      }
      sim.advance_to(tk, rate, keep, first);
      first = false;
      sim.advance_to(sim.time(), rate, keep);  // no step: the samples up to the boundary
      LiveFrame f{sim.snapshot_at(tk), sim.sample_at(tk), sim.state()};
      {
        std::lock_guard l(m_);
        samples_.insert(samples_.end(), got.begin(), got.end());
        frames_.push_back(std::move(f));
      }
      got.clear();
      done_.notify_all();
    }
  } catch (const std::exception& e) {
    {
      std::lock_guard l(m_);
      error_ = e.what();
      failure_ = std::current_exception();
      running_ = false;
    }
    done_.notify_all();
  }
}

void LiveRun::set_horizon(double t) {
  if (!std::isfinite(t)) return;
  {
    std::lock_guard l(m_);
    horizon_ = std::max(horizon_, t + ahead_);
  }
  wake_.notify_all();
}

void LiveRun::restart(std::shared_ptr<const Model> model) {
  stop();
  {
    std::lock_guard l(m_);
    frames_.clear();
    samples_.clear();
    error_.clear();
    failure_ = nullptr;
    horizon_ = ahead_;
    ++generation_;
  }
  launch({std::move(model), false, {}, 0});
}

double LiveRun::change(std::shared_ptr<const Model> model, double t) {
  stop();
  Start s{std::move(model), true, {}, 0};
  {
    std::lock_guard l(m_);
    if (!frames_.empty()) {
      const long k = index_at(t);
      s.from = frames_[static_cast<size_t>(k)].state;
      // What the run had emitted when the frame was taken: everything up to its time and up to
      // the step boundary (within rounding, the boundary can fall just short of the frame time).
      const double cut_t = std::max(s.from.t, frames_[static_cast<size_t>(k)].snap.t);
      size_t n = static_cast<size_t>(k) + 1;
      while (n < frames_.size() && frames_[n].snap.t <= cut_t) ++n;
      frames_.resize(n);
      auto cut = std::upper_bound(samples_.begin(), samples_.end(), cut_t,
                                  [](double x, const Sample& a) { return x < a.t; });
      samples_.erase(cut, samples_.end());
      error_.clear();
      failure_ = nullptr;
      horizon_ = frames_.back().snap.t + ahead_;
      s.next_frame = static_cast<long>(n);
    }
  }
  if (s.next_frame == 0) {  // nothing computed yet: the same as a restart
    restart(s.model);
    return 0;
  }
  const double ts = s.from.t;
  launch(std::move(s));
  return ts;
}

long LiveRun::index_at(double t) const {
  const long n = static_cast<long>(frames_.size());
  const long k = std::isfinite(t) ? static_cast<long>(std::floor(t * fps_ + 1e-9)) : n - 1;
  return std::clamp(k, 0L, n - 1);
}

double LiveRun::computed() const {
  std::lock_guard l(m_);
  return frames_.empty() ? -1 : frames_.back().snap.t;
}

long LiveRun::frames() const {
  std::lock_guard l(m_);
  return static_cast<long>(frames_.size());
}

bool LiveRun::frame_at(double t, LiveFrame& out) const {
  std::lock_guard l(m_);
  if (frames_.empty()) return false;
  out = frames_[static_cast<size_t>(index_at(t))];
  return true;
}

void LiveRun::samples_between(double t0, double t1, std::vector<Sample>& out) const {
  std::lock_guard l(m_);
  auto a = std::upper_bound(samples_.begin(), samples_.end(), t0,
                            [](double x, const Sample& s) { return x < s.t; });
  auto b = std::upper_bound(samples_.begin(), samples_.end(), t1,
                            [](double x, const Sample& s) { return x < s.t; });
  if (a < b) out.insert(out.end(), a, b);
}

std::vector<Sample> LiveRun::all_samples() const {
  std::lock_guard l(m_);
  return samples_;
}

std::vector<FrameSnapshot> LiveRun::all_frames() const {
  std::lock_guard l(m_);
  std::vector<FrameSnapshot> r;
  r.reserve(frames_.size());
  for (const auto& f : frames_) r.push_back(f.snap);
  return r;
}

int LiveRun::generation() const {
  std::lock_guard l(m_);
  return generation_;
}

std::string LiveRun::error() const {
  std::lock_guard l(m_);
  return error_;
}

void LiveRun::rethrow_error() const {
  std::exception_ptr f;
  {
    std::lock_guard l(m_);
    f = failure_;
  }
  if (f) std::rethrow_exception(f);
}

std::vector<LoadPart> LiveRun::load_parts() const {
  std::lock_guard l(m_);
  return parts_;
}

bool LiveRun::wait_for(double t, double timeout_s) const {
  std::unique_lock l(m_);
  horizon_ = std::max(horizon_, t);
  wake_.notify_all();
  const double eps = 1e-9 * std::max(1.0, std::abs(t));
  auto have = [&] { return !frames_.empty() && frames_.back().snap.t >= t - eps; };
  done_.wait_for(l, std::chrono::duration<double>(timeout_s),
                 [&] { return have() || !error_.empty() || !running_; });
  return have();
}

}  // namespace bs::ui
