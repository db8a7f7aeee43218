// Run summary; see analysis.hpp.
#include "physics/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/json.hpp"
#include "physics/summary_keys.hpp"

namespace bs {

AnalysisWindow AnalysisWindow::for_model(const Model& m, double duration) {
  AnalysisWindow w;
  const double T = m.waves.period();
  const double start_min = std::max(m.waves.ramp_time(), 0.5 * duration);
  // An irregular sea that repeats: whole repeat periods when one fits (the mean over one is the
  // mean of the periodic record); otherwise whole peak periods.
  double unit = T;
  const double Tr = m.waves.irregular() ? m.sea.repeat_period : 0.0;
  if (Tr > 0 && duration - start_min >= Tr * (1 - 1e-9)) unit = Tr;
  const int n = static_cast<int>(std::floor((duration - start_min) / unit + 1e-9));
  w.t1 = duration;
  if (n >= 1) {
    w.t0 = duration - n * unit;
    w.periods = static_cast<int>(std::floor((w.t1 - w.t0) / T + 1e-9));
  } else {
    w.periods = 0;
    w.t0 = 0;
  }
  w.repeat_periods = unit == Tr && n >= 1 ? n : 0;
  // Too short to trust a mean: fewer than 5 wave periods (regular), less than one repeat period
  // (a repeating irregular sea) or than 100 peak periods (one that does not repeat).
  const double len = w.t1 - w.t0;
  char buf[256];
  if (!m.waves.enabled()) {
  } else if (!m.waves.irregular()) {
    if (w.periods < 5)
      std::snprintf(buf, sizeof buf,
                    "the analysis window holds %d whole wave periods (fewer than 5): the mean "
                    "power is not converged; run at least %.4g s (ramp %.4g s + 10 periods)",
                    w.periods, m.waves.ramp_time() + 10 * T, m.waves.ramp_time()),
          w.warning = buf;
  } else if (Tr > 0) {
    if (w.repeat_periods < 1)
      std::snprintf(buf, sizeof buf,
                    "the analysis window (%.4g s) is shorter than the sea's repeat period "
                    "%.4g s: the mean power depends on where it starts; run at least %.4g s",
                    len, Tr, std::max(2 * Tr, m.waves.ramp_time() + Tr)),
          w.warning = buf;
  } else if (len < 100 * T) {
    std::snprintf(buf, sizeof buf,
                  "the analysis window (%.4g s) holds fewer than 100 peak periods of a sea that "
                  "does not repeat: the mean power is a short-record estimate; run at least "
                  "%.4g s",
                  len, std::max(200 * T, m.waves.ramp_time() + 100 * T)),
        w.warning = buf;
  }
  return w;
}

RunAnalysis::RunAnalysis(const Model& m, double duration)
    : m_(&m), win_(AnalysisWindow::for_model(m, duration)), duration_(duration) {}

void RunAnalysis::add(const Sample& s) {
  if (s.t >= win_.t0 - 1e-12 && s.t <= win_.t1 + 1e-12) {
    times_.push_back(s.t);
    pitch_.push_back(s.euler.y());
    heave_.push_back(s.position.z());
  }
  energy_end_ = std::max(energy_end_, s.energy_absorbed);
  if (!have_samples_ || s.t < first_.t) first_ = s;
  if (!have_samples_ || s.t >= last_.t) last_ = s;
  have_samples_ = true;
}

void RunAnalysis::set_window_ends(const Sample& s0, const Sample& s1, std::string how) {
  s0_ = s0;
  s1_ = s1;
  have_ends_ = true;
  window_ends_how_ = std::move(how);
}

Vec3 RunAnalysis::load_mean(size_t k) const {
  const double dt = s1_.t - s0_.t;
  if (!have_ends_ || !(dt > 0) || s0_.impulse.size() < 3 * (k + 1) ||
      s1_.impulse.size() < 3 * (k + 1))
    return Vec3::Zero();
  return Vec3(s1_.impulse[3 * k] - s0_.impulse[3 * k],
              s1_.impulse[3 * k + 1] - s0_.impulse[3 * k + 1],
              s1_.impulse[3 * k + 2] - s0_.impulse[3 * k + 2]) /
         dt;
}

static double half_range(const std::vector<double>& v) {
  if (v.empty()) return 0;
  auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return 0.5 * (*hi - *lo);
}

double RunAnalysis::mean_power() const {
  const double dt = win_.t1 - win_.t0;
  if (!have_ends_ || dt <= 0) return 0;
  return (s1_.energy_absorbed - s0_.energy_absorbed) / dt;
}

double RunAnalysis::drift_speed() const {
  const double dt = win_.t1 - win_.t0;
  if (!have_ends_ || dt <= 0) return 0;
  const Vec2 d = m_->waves.direction();
  const Vec3 dx = s1_.position - s0_.position;
  return (dx.x() * d.x() + dx.y() * d.y()) / dt;
}

double RunAnalysis::pitch_amplitude() const {
  return half_range(pitch_);
}
double RunAnalysis::heave_amplitude() const {
  return half_range(heave_);
}

double RunAnalysis::tracer_drift() const {
  const double dt = win_.t1 - win_.t0;
  if (!have_ends_ || dt <= 0 || s0_.markers.empty()) return 0;
  const Vec2 d = m_->waves.direction();
  double sum = 0;
  for (size_t i = 0; i < s0_.markers.size(); ++i) {
    const Vec3 dx = s1_.markers[i] - s0_.markers[i];
    sum += dx.x() * d.x() + dx.y() * d.y();
  }
  return sum / (static_cast<double>(s0_.markers.size()) * dt);
}

double RunAnalysis::encounter_frequency_hz() const {
  // w_e = w - k U (U = drift along the wave direction).
  return (m_->waves.omega() - m_->waves.k() * drift_speed()) / (2 * kPi);
}

EnergyBalance energy_balance(const Sample& a, const Sample& b) {
  // W_hydro = pressure work (hydrostatic, incident, disturbance, impulsive) + damping work
  // (linear damping matrix and viscous drag, <= 0: dissipated).
  const double w_hydro = b.work_hydro - a.work_hydro, w_drag = b.work_damping - a.work_damping;
  EnergyBalance e;
  e.pressure_work = w_hydro - w_drag;
  e.damping_dissipated = -w_drag;
  e.pto_absorbed = b.energy_absorbed - a.energy_absorbed;
  e.external_work = b.work_external - a.work_external;
  e.mechanical_energy_change = b.mechanical_energy - a.mechanical_energy;
  e.error = e.mechanical_energy_change - (w_hydro + e.external_work - e.pto_absorbed);
  return e;
}

double RunAnalysis::pitch_frequency_measured_hz() const {
  if (pitch_.size() <= 4) return 0;
  double mean = 0;
  for (double p : pitch_) mean += p;
  mean /= static_cast<double>(pitch_.size());
  std::vector<double> ups;
  for (size_t i = 1; i < pitch_.size(); ++i)
    if (pitch_[i - 1] < mean && pitch_[i] >= mean) {
      const double f = (mean - pitch_[i - 1]) / (pitch_[i] - pitch_[i - 1]);
      ups.push_back(times_[i - 1] + f * (times_[i] - times_[i - 1]));
    }
  return ups.size() >= 2 ? (ups.size() - 1) / (ups.back() - ups.front()) : 0.0;
}

double RunAnalysis::energy_absorbed() const {
  return have_ends_ ? s1_.energy_absorbed : energy_end_;
}

const std::vector<LoadPart>& RunAnalysis::mean_load_parts() const {
  static const std::vector<LoadPart> none;
  return have_ends_ ? parts_ : none;
}

Vec3 RunAnalysis::momentum_rate() const {
  const double dt = s1_.t - s0_.t;
  return have_ends_ && dt > 0 ? Vec3((s1_.momentum - s0_.momentum) / dt) : Vec3::Zero();
}

Json RunAnalysis::summary(const RunStop* stop) const {
  return make_summary(*this, stop);
}

std::string RunAnalysis::json(const RunStop* stop) const {
  return json_document(summary(stop));
}

std::string RunAnalysis::step_warning() const {
  const Model& m = *m_;
  if (!m.waves.enabled() || !(m.dt > 0)) return "";
  const double steps = m.waves.period() / m.dt;
  if (steps >= 20.0) return "";
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "the time step %.4g s is only %.3g steps per wave period (%.4g s); means need 20 "
                "or more: raise solver.steps_per_period (default 100) or lower solver.dt",
                m.dt, steps, m.waves.period());
  return buf;
}

std::string RunAnalysis::coefficient_warning() const {
  const Model& m = *m_;
  const std::string model = m.params.text("hydro.model");
  if (!m.waves.enabled() || m.waves.irregular() || m.params.text("hydro.database").empty() ||
      (model != "cummins" && model != "froude-krylov"))
    return "";
  const double f = m.wave_spec.frequency_hz, fe = encounter_frequency_hz();
  if (!(f > 0) || !std::isfinite(fe) || !(std::abs(fe - f) > 0.05 * f)) return "";
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "the body meets the waves at %.4g Hz, %.3g %% off their %.4g Hz (drift %.3g m/s), "
                "while the database's excitation, damping and drift coefficients are zero-speed "
                "values read at the wave frequency: the means are the model's, not a forward-speed "
                "theory's",
                fe, 100 * std::abs(fe / f - 1), f, drift_speed());
  return buf;
}

std::string RunAnalysis::energy_warning() const {
  const EnergyBalance e = energy_balance(first_, last_);
  const double flow =
      std::max({std::abs(e.pressure_work), std::abs(e.damping_dissipated), std::abs(e.pto_absorbed),
                std::abs(e.external_work), std::abs(e.mechanical_energy_change)});
  if (!(std::abs(e.error) > std::max(0.01 * flow, 1e-3))) return "";
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "the energy balance is off by %.4g J (%.3g %% of the largest energy flow, "
                "%.4g J): the time step (solver.dt, solver.steps_per_period) is too coarse for "
                "this motion or the model is wrong here; do not trust the means",
                e.error, flow > 0 ? 100 * std::abs(e.error) / flow : 0.0, flow);
  return buf;
}

}  // namespace bs
