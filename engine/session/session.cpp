// Explorer session: parameter changes with per-parameter apply rules; see session.hpp.
#include "session/session.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "physics/analysis.hpp"

namespace bs::ui {

Apply apply_mode(const std::string& key) {
  auto starts = [&](const char* p) { return key.rfind(p, 0) == 0; };
  if (starts("pto.") || starts("external.")) return Apply::Live;
  if (starts("render.") || key == "output.dir") return Apply::View;
  return Apply::Reset;
}

const char* apply_name(Apply a) {
  switch (a) {
    case Apply::Live:
      return "live";
    case Apply::Reset:
      return "reset";
    case Apply::View:
      return "view";
  }
  return "?";
}

Session::Session(Scenario params, std::string source)
    : params_(std::move(params)), source_(std::move(source)) {
  rebuild(false);
}

Simulation& Session::sim() {
  if (!sim_) throw std::logic_error("Session::sim(): the simulation runs on the worker");
  return *sim_;
}

const Simulation& Session::sim() const {
  if (!sim_) throw std::logic_error("Session::sim(): the simulation runs on the worker");
  return *sim_;
}

void Session::run_on_worker(double ahead_s) {
  live_ = std::make_unique<LiveRun>(model_, params_.real("render.fps"), ahead_s);
  sim_.reset();
  shown_ = 0;
  samples_.clear();
  started_ = false;
  ends_ = {};
  segment_start_ = 0;
  ++generation_;
  if (!live_->wait_for(0)) live_->rethrow_error();
}

// On the worker: a live change hands the new model to the worker at the shown frame; anything
// else restarts it at t = 0. The first frame of a restarted run is waited for, so a model the
// Simulation refuses is reported here (and the old one goes on).
void Session::rebuild_on_worker(bool live) {
  auto model = std::make_shared<const Model>(Model::build(params_, source_, model_.get()));
  if (live && live_->frames() > 0) {
    const double ts = live_->change(model, shown_);
    model_ = model;
    ends_ = {};
    segment_start_ = ts;
    return;
  }
  live_->restart(model);
  if (!live_->wait_for(0) && live_->frames() == 0) {
    try {
      live_->rethrow_error();
    } catch (...) {
      live_->restart(model_);
      throw;
    }
  }
  model_ = model;
  shown_ = 0;
  samples_.clear();
  started_ = false;
  ends_ = {};
  segment_start_ = 0;
  ++generation_;
}

void Session::show_samples(double t) {
  while (!samples_.empty() && samples_.back().t > t) samples_.pop_back();
  const size_t n = samples_.size();
  live_->samples_between(samples_.empty() ? -1.0 : samples_.back().t, t, samples_);
  if (on_sample)
    for (size_t i = n; i < samples_.size(); ++i) on_sample(samples_[i]);
}

double Session::show(double t) {
  if (!live_) return time();
  const double c = live_->computed();
  if (c < 0 || !std::isfinite(t)) return shown_;
  const double fps = live_->fps();
  const long k = static_cast<long>(std::floor(std::clamp(t, 0.0, c) * fps + 1e-9));
  shown_ = std::min(c, static_cast<double>(k) / fps);
  show_samples(shown_);
  live_->set_horizon(shown_);
  return shown_;
}

State Session::state() const {
  if (!live_) return sim_->state();
  LiveFrame f;
  if (!live_->frame_at(shown_, f)) live_->rethrow_error();
  return f.state;
}

FrameSnapshot Session::snapshot_at(double t) const {
  if (!live_) return sim_->snapshot_at(t);
  LiveFrame f;
  if (!live_->frame_at(t, f)) {
    live_->wait_for(0);
    if (!live_->frame_at(t, f)) live_->rethrow_error();
  }
  return f.snap;
}

void Session::rebuild(bool live) {
  if (live_) return rebuild_on_worker(live);
  auto model = std::make_shared<const Model>(Model::build(params_, source_, model_.get()));
  if (!live || !sim_ || sim_->state().step == 0) {
    // Fresh run at t = 0 (a live change before the first step is the same as a restart).
    model_ = model;
    sim_ = std::make_unique<Simulation>(model_);
    samples_.clear();
    started_ = false;
    ends_ = {};
    segment_start_ = 0;
    ++generation_;
    return;
  }
  // Continue from the current state with the new model (Simulation::adopt_state: multistep
  // history restarted, clutch re-evaluated for the new PTO).
  flush_pending();
  auto sim = std::make_unique<Simulation>(model);
  sim->adopt_state(sim_->state());
  const double t = sim->time();
  model_ = model;
  sim_ = std::move(sim);
  ends_ = {};
  segment_start_ = t;
}

Apply Session::set(const std::string& key, const ParamValue& v, const std::string& origin) {
  const Scenario old = params_;
  params_.set(key, v, origin);  // validates type and range
  const Apply a = apply_mode(key);
  try {
    if (a != Apply::View) rebuild(a == Apply::Live);
  } catch (...) {
    params_ = old;
    throw;
  }
  const ParamSpec* spec = params_.table().find(key);
  changes_.push_back({a == Apply::Live ? segment_start_ : time(), key,
                      Scenario::format_value(*spec, params_.value(key)), a});
  return a;
}

Apply Session::apply_override(const std::string& assignment) {
  Scenario tmp = params_;
  tmp.apply_override(assignment);
  const std::string key = assignment.substr(0, assignment.find('='));
  auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
    return s;
  };
  const std::string k = trim(key);
  return set(k, tmp.value(k), "--set " + assignment);
}

void Session::reset() {
  rebuild(false);
}

void Session::record(const Sample& s) {
  samples_.push_back(s);
  if (on_sample) on_sample(s);
}

void Session::flush_pending() {
  if (!started_ || !sim_) return;
  sim_->advance_to(sim_->time(), model_->output_rate, [this](const Sample& s) { record(s); });
}

void Session::advance_to(double t_end) {
  if (live_) {
    if (!live_->wait_for(t_end)) {
      live_->rethrow_error();
      throw ModelError("the live run stopped at t = " + std::to_string(live_->computed()) + " s");
    }
    show(t_end);
    return;
  }
  const bool first = !started_;
  started_ = true;
  sim_->advance_to(
      t_end, model_->output_rate, [this](const Sample& s) { record(s); }, first);
}

void Session::step(int n) {
  if (live_) return advance_to(shown_ + n / live_->fps());
  for (int i = 0; i < n; ++i) {
    if (!started_) advance_to(sim_->time());  // the t = 0 sample
    sim_->step();
    advance_to(sim_->time());
  }
}

void Session::run_to(double t_end) {
  if (live_) return advance_to(t_end);
  const AnalysisWindow w = AnalysisWindow::for_model(*model_, t_end);
  const double eps = 1e-9 * sim_->dt();
  const int gen = generation_;
  if (time() <= w.t0 + eps) {
    advance_to(w.t0);
    const Sample s0 = sim_->sample_at(w.t0);
    advance_to(t_end);
    if (gen == generation_) {
      ends_.valid = true;
      ends_.t1 = t_end;
      ends_.s0 = s0;
      ends_.s1 = sim_->sample_at(t_end);
    }
  } else {
    advance_to(t_end);
  }
}

FrameSnapshot Session::snapshot() const {
  return snapshot_at(time());
}

Sample Session::sample_now() const {
  if (!live_) return sim_->sample_now();
  LiveFrame f;
  if (!live_->frame_at(shown_, f)) live_->rethrow_error();
  return f.sample;
}

std::string Session::summary_json() const {
  const double T = time();
  RunAnalysis a(*model_, T);
  a.set_load_parts(live_ ? live_->load_parts() : sim_->load_parts());
  for (const auto& s : samples_) a.add(s);
  const bool exact = ends_.valid && std::abs(ends_.t1 - T) <= 1e-9 * std::max(1.0, T);
  const auto& w = a.window();
  // The JSON says how the window ends were obtained (the CLI's summary has exact ends).
  if (exact) {
    a.set_window_ends(ends_.s0, ends_.s1, "exact");
  } else {
    Sample s1 = sample_now();
    Sample s0 = interpolate_samples(samples_, w.t0);
    if (!samples_.empty() && w.t0 < samples_.front().t) s0 = samples_.front();
    a.set_window_ends(s0, s1, "interpolated");
  }
  return a.json();
}

LiveSummary Session::live_summary(int max_periods) const {
  LiveSummary r;
  const Model& m = *model_;
  r.wave_power_per_metre = m.waves.power_per_metre(m.rho);
  if (samples_.size() < 2 || !m.waves.enabled()) return r;
  const double T = m.waves.period();
  const double t1 = samples_.back().t;
  const double start = std::max(segment_start_, m.waves.ramp_time());
  const int n = std::min(max_periods, static_cast<int>(std::floor((t1 - start) / T + 1e-9)));
  if (n < 1) return r;
  r.periods = n;
  r.t1 = t1;
  r.t0 = t1 - n * T;
  const Sample s0 = interpolate_samples(samples_, r.t0);
  const Sample& s1 = samples_.back();
  const double dt = r.t1 - r.t0;
  r.mean_power = (s1.energy_absorbed - s0.energy_absorbed) / dt;
  const Vec2 d = m.waves.direction();
  const Vec3 dx = s1.position - s0.position;
  r.drift_speed = (dx.x() * d.x() + dx.y() * d.y()) / dt;
  r.capture_width_ratio = r.wave_power_per_metre > 0
                              ? r.mean_power / (r.wave_power_per_metre * 2 * m.hull.radius)
                              : NAN;
  double plo = 1e300, phi = -1e300, zlo = 1e300, zhi = -1e300;
  for (auto it = samples_.rbegin(); it != samples_.rend() && it->t >= r.t0 - 1e-12; ++it) {
    plo = std::min(plo, it->euler.y());
    phi = std::max(phi, it->euler.y());
    zlo = std::min(zlo, it->position.z());
    zhi = std::max(zhi, it->position.z());
  }
  r.pitch_amplitude = 0.5 * (phi - plo);
  r.heave_amplitude = 0.5 * (zhi - zlo);
  return r;
}

}  // namespace bs::ui
