// Time integration of the coupled system; see simulation.hpp and docs/physics.md
// "Time integration" and "Clutch stick/slip".
#include "physics/simulation.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "core/allocator.hpp"
#include "core/error.hpp"
#include "physics/hydro_registry.hpp"
#include "physics/integrator.hpp"

namespace bs {

using L = StateLayout;

namespace {
Quat quat_of(const VecX& y) {
  return Quat(y[L::Q], y[L::Q + 1], y[L::Q + 2], y[L::Q + 3]);
}
constexpr int kMaxEventsPerStep = 8;
}  // namespace

Simulation::Simulation(std::shared_ptr<const Model> model)
    : Simulation(model, make_hydro_model(*model)) {}

Simulation::Simulation(std::shared_ptr<const Model> model, std::unique_ptr<HydroModel> hydro)
    : model_(std::move(model)),
      hydro_(std::move(hydro)),
      dyn_(*model_),
      clutch_(model_->pto, dyn_.has_pendulum()),
      dt_(model_->dt) {
  keep_large_allocations();  // the state is copied every step (core/allocator.hpp)
  init();
}

Simulation::~Simulation() = default;

void Simulation::init() {
  const Model& m = *model_;
  n_hydro_ = hydro_->state_size();
  marker_offset_ = L::HYDRO + n_hydro_;
  impulse_offset_ = marker_offset_ + 3 * m.marker_count;
  parts_ = hydro_->load_parts();
  n_model_parts_ = static_cast<int>(parts_.size());
  parts_.push_back(
      {"added_mass_inertia", true, "-A nu_dot: the acceleration part of the hydrodynamic load"});
  parts_.push_back({"external", true, "the external load (external.*)"});
  parts_.push_back({"gravity", true, "weight of hull and pendulum"});
  n_ = impulse_offset_ + 3 * static_cast<int>(parts_.size());
  VecX y = VecX::Zero(n_);
  y.segment<3>(L::X) = m.init_position;
  Quat q = quat_from_euler(m.init_euler.x(), m.init_euler.y(), m.init_euler.z());
  y.segment<4>(L::Q) << q.w(), q.x(), q.y(), q.z();
  y.segment<3>(L::V) = m.init_velocity;
  y.segment<3>(L::W) = m.init_angular_velocity;
  if (dyn_.has_pendulum()) {
    y[L::ETA] = m.pendulum.initial_angle;
    y[L::ETA_DOT] = m.pendulum.initial_rate;
  }
  if (n_hydro_ > 0) hydro_->initial_state(y.data() + L::HYDRO);
  const Vec2 d = m.waves.direction();
  for (int i = 0; i < m.marker_count; ++i) {
    Vec2 p = m.marker_start + i * m.marker_spacing * d;
    y.segment<3>(marker_offset_ + 3 * i) = Vec3(p.x(), p.y(), m.waves.elevation(p.x(), p.y(), 0));
  }
  apply_prescribed(0.0, y);
  state_ = State{};
  state_.t = 0;
  state_.y = y;
  const ClutchState c =
      clutch_.initial(y[L::ETA_DOT], [&] { return clutch_torque_needed(0.0, state_.y); });
  state_.mode = c.mode;
  state_.slip_dir = c.dir;
  segments_.clear();
  interpolate_events_ = m.event_hydro == Model::EventHydro::Interpolated ||
                        (m.event_hydro == Model::EventHydro::Auto && hydro_->expensive());
  const Eval e0 = derivative(0.0, state_.y, c);
  state_.pto_torque = e0.pto_torque;
  state_.hydro_now = e0.hydro;
  take_memo();
}

void Simulation::take_memo() {
  memo_stale_ = hydro_->lazy_memo();
  state_.hydro_memo = memo_stale_ ? nullptr : hydro_->memo();
}

void Simulation::refresh_memo() const {
  // state() is const for its callers; the memo is a cache of the model's history at this state.
  const_cast<Simulation*>(this)->state_.hydro_memo = hydro_->memo();
  memo_stale_ = false;
}

void Simulation::set_state(const State& s) {
  state_ = s;
  memo_stale_ = false;
  segments_.clear();
  next_k_ = -1;
  hydro_->restore(kinematics(s.t, s.y), n_hydro_ ? s.y.data() + L::HYDRO : nullptr,
                  s.hydro_memo.get());
}

void Simulation::adopt_state(State s) {
  s.history.clear();  // derivatives of the other model: restart the multistep method
  const double rate = s.y[L::ETA_DOT];
  double hold = 0;
  const ClutchState c =
      clutch_.initial(rate, [&] { return hold = clutch_torque_needed(s.t, s.y); });
  s.mode = c.mode;
  s.slip_dir = c.dir;
  s.pto_torque = clutch_.torque(c, rate, hold);
  set_state(s);
}

BodyKinematics Simulation::kinematics(double t, const VecX& y) const {
  BodyKinematics b;
  b.t = t;
  b.position = y.segment<3>(L::X);
  b.orientation = quat_of(y).normalized();
  b.R = b.orientation.toRotationMatrix();
  b.v = y.segment<3>(L::V);
  b.w = y.segment<3>(L::W);
  return b;
}

void Simulation::apply_prescribed(double t, VecX& y) const {
  if (!hydro_->prescribes_hull()) return;
  PrescribedMotion pm = hydro_->prescribed(t);
  y.segment<3>(L::X) = pm.position;
  y.segment<4>(L::Q) << pm.orientation.w(), pm.orientation.x(), pm.orientation.y(),
      pm.orientation.z();
  y.segment<3>(L::V) = pm.v;
  y.segment<3>(L::W) = pm.w;
}

void Simulation::normalize(VecX& y) const {
  y.segment<4>(L::Q).normalize();
}

namespace {
// The generalized accelerations of the 7 DOF and the pendulum torque, from the assembled
// M nu' = Q - h (docs/physics.md "Equations of motion", "Clutch stick/slip"): prescribed hull
// motion (only the pendulum free), the pendulum locked or absent (6x6, then the torque that
// holds it), or all seven free with the clutch's torque T.
struct Accelerations {
  Vec7 nud = Vec7::Zero();
  double torque = 0;       // on the pendulum relative to the hull
  double hold_torque = 0;  // the holding torque while locked (0 otherwise)
};
Accelerations solve_accelerations(const Mat7& M, const Vec7& Q, const Vec7& h, bool pend,
                                  bool locked, double free_torque,
                                  const PrescribedMotion* prescribed) {
  Accelerations a;
  double T = locked ? 0.0 : free_torque;
  if (prescribed) {
    a.nud.head<3>() = prescribed->v_dot;
    a.nud.segment<3>(3) = prescribed->w_dot;
    if (pend) {
      const double rhs = Q(6) - h(6) - M.row(6).head<6>().dot(a.nud.head<6>());
      if (locked) {
        a.hold_torque = -rhs;
        T = a.hold_torque;
      } else {
        a.nud(6) = (rhs + T) / M(6, 6);
      }
    }
  } else if (!pend || locked) {
    const Vec6 rhs = Q.head<6>() - h.head<6>();
    a.nud.head<6>() = M.topLeftCorner<6, 6>().partialPivLu().solve(rhs);
    if (pend) {
      a.hold_torque = M.row(6).head<6>().dot(a.nud.head<6>()) + h(6) - Q(6);
      T = a.hold_torque;
    }
  } else {
    Vec7 rhs = Q - h;
    rhs(6) += T;
    a.nud = M.partialPivLu().solve(rhs);
  }
  a.torque = T;
  return a;
}
}  // namespace

Simulation::Eval Simulation::derivative(double t, const VecX& y, const ClutchState& c) {
  const Model& m = *model_;
  Eval e;
  e.f = VecX::Zero(n_);
  // 1. The pose (a prescribed hull overrides the state's) and the hydro model's output.
  const bool prescribed = hydro_->prescribes_hull();
  PrescribedMotion pm;
  VecX yy;
  const VecX* yp = &y;
  if (prescribed) {
    pm = hydro_->prescribed(t);
    yy = y;
    apply_prescribed(t, yy);
    yp = &yy;
  }
  const BodyKinematics kin = kinematics(t, *yp);
  HydroOutput hy;
  double* ydot = n_hydro_ ? e.f.data() + L::HYDRO : nullptr;
  if (hold_) {
    held_hydro(t, hy, ydot);
    ++counters_.interpolated;
  } else {
    hydro_->evaluate(kin, n_hydro_ ? yp->data() + L::HYDRO : nullptr, hy, ydot);
    ++counters_.evaluations;
  }

  // 2. Assembly and the accelerations.
  Vec7 nu;
  nu << kin.v, kin.w, (*yp)[L::ETA_DOT];
  const double eta = (*yp)[L::ETA];
  Mat7 M;
  Vec7 h;
  dyn_.terms(eta, nu, M, h);
  M.topLeftCorner<6, 6>() += hy.added_mass;
  Vec7 Q = dyn_.gravity(kin.R, eta);
  const Vec6 fext = m.external.at(t, kin.position, kin.R, kin.v);
  Q.head<6>() += hy.wrench + fext;
  const bool pend = dyn_.has_pendulum(), locked = c.mode == ClutchMode::Locked;
  const Accelerations acc =
      solve_accelerations(M, Q, h, pend, locked, locked ? 0.0 : clutch_.free_torque(c, nu(6)),
                          prescribed ? &pm : nullptr);
  const Vec7& nud = acc.nud;
  const double T = acc.torque;
  e.hold_torque = acc.hold_torque;
  e.pto_torque = T;

  // 3. The rates of the state: pose, velocities, energy integrals, markers, force budget.
  const Quat q = kin.orientation;
  const Quat qd_half(0, 0.5 * kin.w.x(), 0.5 * kin.w.y(), 0.5 * kin.w.z());
  const Quat qd = q * qd_half;  // qdot = 1/2 q (0, w_body)
  e.f.segment<3>(L::X) = kin.R * kin.v;
  e.f.segment<4>(L::Q) << qd.w(), qd.x(), qd.y(), qd.z();
  e.f.segment<3>(L::V) = nud.head<3>();
  e.f.segment<3>(L::W) = nud.segment<3>(3);
  e.f[L::ETA] = pend ? nu(6) : 0.0;
  e.f[L::ETA_DOT] = pend ? nud(6) : 0.0;
  e.f[L::E_PTO] = pend ? -T * nu(6) : 0.0;
  const Vec6 nu6 = nu.head<6>();
  e.f[L::W_EXT] = fext.dot(nu6);
  e.f[L::W_HYDRO] = (hy.wrench - hy.added_mass * nud.head<6>()).dot(nu6);
  e.f[L::W_DAMP] = hy.wrench_damping.dot(nu6);
  for (int i = 0; i < m.marker_count; ++i) {
    const Vec3 p = y.segment<3>(marker_offset_ + 3 * i);
    e.f.segment<3>(marker_offset_ + 3 * i) = m.waves.at(p, t).vel;
  }
  // Force budget: every part's force in inertial axes (its time integral is in the state).
  double* imp = e.f.data() + impulse_offset_;
  for (int k = 0; k < n_model_parts_ && k < static_cast<int>(hy.parts.size()); ++k)
    Eigen::Map<Vec3>(imp + 3 * k) = kin.R * hy.parts[k].head<3>();
  Eigen::Map<Vec3>(imp + 3 * n_model_parts_) = kin.R * (-hy.added_mass * nud.head<6>()).head<3>();
  Eigen::Map<Vec3>(imp + 3 * n_model_parts_ + 3) = kin.R * fext.head<3>();
  Eigen::Map<Vec3>(imp + 3 * n_model_parts_ + 6) = Vec3(0, 0, -m.total_mass() * m.gravity);
  e.hydro = std::move(hy);
  return e;
}

void Simulation::held_hydro(double t, HydroOutput& out, double* ydot) const {
  const HydroHold& H = *hold_;
  const double s = H.t1 > H.t0 ? std::clamp((t - H.t0) / (H.t1 - H.t0), 0.0, 1.0) : 0.0;
  const HydroOutput &a = H.a->hydro, &b = H.b->hydro;
  out = a;
  if (ydot)
    for (int i = 0; i < n_hydro_; ++i)
      ydot[i] = (1 - s) * H.a->f[L::HYDRO + i] + s * H.b->f[L::HYDRO + i];
  if (s == 0) return;
  auto mix = [s](auto& x, const auto& p, const auto& q) { x = p + s * (q - p); };
  mix(out.wrench, a.wrench, b.wrench);
  mix(out.added_mass, a.added_mass, b.added_mass);
  mix(out.wrench_hydrostatic, a.wrench_hydrostatic, b.wrench_hydrostatic);
  mix(out.wrench_froude_krylov, a.wrench_froude_krylov, b.wrench_froude_krylov);
  mix(out.wrench_damping, a.wrench_damping, b.wrench_damping);
  for (size_t k = 0; k < out.parts.size() && k < b.parts.size(); ++k)
    mix(out.parts[k], a.parts[k], b.parts[k]);
  mix(out.wetted_area, a.wetted_area, b.wetted_area);
  mix(out.displaced_volume, a.displaced_volume, b.displaced_volume);
}

double Simulation::clutch_torque_needed(double t, const VecX& y) {
  VecX y0 = y;
  y0[L::ETA_DOT] = 0.0;
  return derivative(t, y0, {ClutchMode::Locked, 0}).hold_torque;
}

VecX Simulation::rk4(double t, const VecX& y, double h, const ClutchState& c, const VecX* k1) {
  VecX out =
      rk4_step([&](double tt, const VecX& yy) { return derivative(tt, yy, c).f; }, t, y, h, k1);
  normalize(out);
  apply_prescribed(t + h, out);
  return out;
}

VecX Simulation::restart_step(double t, const VecX& y, const Eval& e0, double h,
                              const ClutchState& c, Eval& e1) {
  const HydroHold held{t, t, &e0, &e0};
  VecX yp;
  {
    HoldScope scope(*this, held, true);
    yp = rk4(t, y, h, c, &e0.f);
  }
  const Eval ep = derivative(t + h, yp, c);
  const HydroHold lin{t, t + h, &e0, &ep};
  VecX y1;
  {
    HoldScope scope(*this, lin, true);
    y1 = rk4(t, y, h, c, &e0.f);
  }
  e1 = derivative(t + h, y1, c);
  return y1;
}

VecX Simulation::propose(double t, const VecX& y, double h, const ClutchState& c, bool full_step,
                         const VecX* k1) {
  const auto& H = state_.history;
  if (model_->integrator == Integrator::AB4 && full_step && H.size() >= 4) {
    VecX y1 = ab4_step(y, h, H);
    normalize(y1);
    apply_prescribed(t + h, y1);
    return y1;
  }
  return rk4(t, y, h, c, k1);
}

void Simulation::commit(double t0, const VecX& y0, const Eval& e0, double t1, const VecX& y1,
                        const Eval& e1) {
  segments_.push_back(Segment{t0, t1, y0, e0.f, y1, e1.f, e0.pto_torque, e1.pto_torque});
}

double Simulation::locate_switch(double t, const VecX& y, const Eval& e0, double h, const Eval& e1,
                                 const ClutchState& c, VecX& ys, Eval& es) {
  auto g = [&](const VecX& yy, const Eval& ee) {
    return clutch_.event(c, yy[L::ETA_DOT], ee.hold_torque);
  };
  auto probe = [&](double tau) {
    ys = rk4(t, y, tau, c, interpolate_events_ ? &e0.f : nullptr);
    es = derivative(t + tau, ys, c);
    return g(ys, es);
  };
  const double ga = std::max(g(y, e0), 1e-300), gb = g(ys, e1);  // ys = the step's end
  return locate_event(probe, ga, h, gb, 1e-10 * dt_, 1e-13 * (1 + model_->pto.torque));
}

ClutchState Simulation::switch_mode(double t, VecX& y, const ClutchState& c,
                                    const Eval& at_switch) {
  if (c.mode == ClutchMode::Slipping) {
    y[L::ETA_DOT] = 0.0;
    return clutch_.after_stop(clutch_torque_needed(t, y));
  }
  return clutch_.after_breakaway(at_switch.hold_torque);
}

// One solver step: propose, check for a clutch event, split the step at located events (at most
// kMaxEventsPerStep), then hand the accepted state to the hydro model.
void Simulation::step() {
  const double h = dt_;
  const double t_end = state_.t + h;
  segments_.clear();
  double t = state_.t;
  VecX y = state_.y;
  ClutchState c{state_.mode, state_.slip_dir};
  Eval e_t;
  if (!state_.history.empty()) {
    e_t.f = state_.history.back();  // f at the current state, kept from the last step
    e_t.pto_torque = state_.pto_torque;
    e_t.hold_torque = state_.pto_torque;
    e_t.hydro = state_.hydro_now;
  } else {
    e_t = derivative(t, y, c);
  }
  int events = 0;
  bool full_step = true;
  const bool ab4 = model_->integrator == Integrator::AB4;
  while (t < t_end - 1e-12 * h) {
    const double hh = t_end - t;
    VecX y1;
    Eval e1;
    if (interpolate_events_ && ab4 && !(full_step && state_.history.size() >= 4)) {
      y1 = restart_step(t, y, e_t, hh, c, e1);
    } else {
      y1 = propose(t, y, hh, c, full_step, interpolate_events_ ? &e_t.f : nullptr);
      e1 = derivative(t + hh, y1, c);
    }
    const bool event = clutch_.has_events(c) && events < kMaxEventsPerStep &&
                       clutch_.event(c, y1[L::ETA_DOT], e1.hold_torque) < 0;
    if (!event) {
      commit(t, y, e_t, t + hh, y1, e1);
      t += hh;
      y = y1;
      e_t = std::move(e1);
      break;
    }
    // Locate the switch and change mode; with interpolated loads the hydro output inside
    // (t, t + hh] is taken between the two evaluations at its ends (no model evaluation).
    const HydroHold hold{t, t + hh, &e_t, &e1};
    HoldScope scope(*this, hold, interpolate_events_);
    VecX yc = y1;
    Eval ec = e1;
    const double tau = locate_switch(t, y, e_t, hh, e1, c, yc, ec);
    commit(t, y, e_t, t + tau, yc, ec);  // up to the switch, then change mode
    t += tau;
    y = yc;
    ++events;
    ++counters_.events;
    c = switch_mode(t, y, c, ec);
    e_t = derivative(t, y, c);
    state_.history.clear();
    full_step = false;
  }
  if (!full_step) state_.history.clear();
  check_finite(t_end, y);
  state_.t = t_end;
  state_.y = y;
  state_.mode = c.mode;
  state_.slip_dir = c.dir;
  state_.history.push_back(e_t.f);
  if (state_.history.size() > 4) state_.history.erase(state_.history.begin());
  state_.pto_torque = e_t.pto_torque;
  state_.hydro_now = std::move(e_t.hydro);
  ++state_.step;
  ++counters_.steps;
  hydro_->on_step_accepted(kinematics(state_.t, state_.y),
                           n_hydro_ ? state_.y.data() + L::HYDRO : nullptr);
  take_memo();
}

VecX Simulation::interpolate(double t, double* torque) const {
  if (segments_.empty() || t >= segments_.back().t1) {
    if (torque) *torque = state_.pto_torque;
    return state_.y;
  }
  const Segment* s = &segments_.front();
  for (const auto& seg : segments_)
    if (t <= seg.t1) {
      s = &seg;
      break;
    }
  const double h = s->t1 - s->t0;
  if (h <= 0 || t <= s->t0) {
    if (torque) *torque = s->torque0;
    return s->y0;
  }
  const double u = (t - s->t0) / h, u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2,
               h11 = u3 - u2;
  VecX y = h00 * s->y0 + h10 * h * s->f0 + h01 * s->y1 + h11 * h * s->f1;
  y.segment<4>(L::Q).normalize();
  if (torque) *torque = (1 - u) * s->torque0 + u * s->torque1;
  return y;
}

Sample Simulation::make_sample(double t, const VecX& y, double torque) const {
  const Model& m = *model_;
  Sample s;
  s.t = t;
  s.position = y.segment<3>(L::X);
  s.q = quat_of(y).normalized();
  s.euler = euler_from_quat(s.q);
  s.v = y.segment<3>(L::V);
  s.w = y.segment<3>(L::W);
  s.eta7 = y[L::ETA];
  s.eta7_dot = y[L::ETA_DOT];
  // Linear damper: exact from the interpolated rate; clutch: constant while slipping, the
  // holding torque (interpolated) while locked.
  if (m.pto.type == PtoType::Linear) torque = -m.pto.damping * s.eta7_dot;
  s.pto_torque = dyn_.has_pendulum() ? torque : 0.0;
  s.pto_power = -s.pto_torque * s.eta7_dot;
  s.energy_absorbed = y[L::E_PTO];
  s.work_external = y[L::W_EXT];
  s.work_hydro = y[L::W_HYDRO];
  s.work_damping = y[L::W_DAMP];
  s.mechanical_energy = mechanical_energy(y);
  s.wave_elevation = m.waves.elevation(s.position.x(), s.position.y(), t);
  for (int i = 0; i < m.marker_count; ++i)
    s.markers.push_back(y.segment<3>(marker_offset_ + 3 * i));
  s.impulse.assign(y.data() + impulse_offset_, y.data() + n_);
  const BodyKinematics kin = kinematics(t, y);
  Vec7 nu;
  nu << kin.v, kin.w, y[L::ETA_DOT];
  s.momentum = dyn_.linear_momentum(kin.R, y[L::ETA], nu);
  return s;
}

Sample Simulation::sample_at(double t) const {
  double torque = 0;
  VecX y = interpolate(t, &torque);
  return make_sample(t, y, torque);
}

Sample Simulation::sample_now() const {
  return make_sample(state_.t, state_.y, state_.pto_torque);
}

void Simulation::advance_to(double t_end, double rate,
                            const std::function<void(const Sample&)>& on_sample,
                            bool include_start) {
  const double eps = 1e-9 * dt_;
  if (rate > 0 && (rate != sample_rate_ || next_k_ < 0)) {
    sample_rate_ = rate;
    const double x = state_.t * rate;
    next_k_ = include_start ? static_cast<long>(std::ceil(x - 1e-9))
                            : static_cast<long>(std::floor(x + 1e-9)) + 1;
  }
  // Samples due inside the last step (or now), up to t_end: t_k = k / rate exactly.
  auto emit = [&] {
    if (rate <= 0 || !on_sample) return;
    while (next_k_ / rate <= std::min(state_.t, t_end) + eps) {
      on_sample(sample_at(next_k_ / rate));
      ++next_k_;
    }
  };
  emit();
  while (state_.t < t_end - eps) {
    step();
    emit();
  }
}

double Simulation::mechanical_energy(const VecX& y) const {
  const BodyKinematics kin = kinematics(0, y);
  Vec7 nu;
  nu << kin.v, kin.w, y[L::ETA_DOT];
  return dyn_.kinetic_energy(y[L::ETA], nu) + dyn_.potential_energy(kin.position, kin.R, y[L::ETA]);
}

FrameSnapshot Simulation::snapshot_at(double t) const {
  const Model& m = *model_;
  double torque = 0;
  const VecX y = interpolate(t, &torque);
  FrameSnapshot s;
  s.t = t;
  const BodyKinematics kin = kinematics(t, y);
  s.position = kin.position;
  s.orientation = kin.orientation;
  s.hull = m.hull.geometry ? m.hull.geometry->drawn : nullptr;
  s.hull_radius = m.hull.radius;
  s.pendulum = dyn_.has_pendulum();
  if (s.pendulum) {
    s.pendulum_pivot = kin.position + kin.R * m.pendulum.pivot;
    s.pendulum_bob = kin.position + kin.R * m.pendulum.position(y[L::ETA]);
    s.pendulum_axis = kin.R * m.pendulum.axis();
    s.pendulum_mass = m.pendulum.mass;
  }
  s.eta7 = y[L::ETA];
  s.eta7_dot = y[L::ETA_DOT];
  const double ramp = m.waves.ramp(t);
  s.waves.amplitude = m.waves.amplitude() * ramp;
  s.waves.k = m.waves.k();
  s.waves.omega = m.waves.omega();
  s.waves.direction = m.waves.direction();
  s.waves.t = t;
  for (const WaveComponent& c : m.waves.components())
    s.waves.components.push_back({c.amplitude * ramp, c.k, c.omega, c.dir, c.phase});
  if (s.waves.components.empty())  // calm water: a wave of amplitude 0 (same drawing as before)
    s.waves.components.push_back({0.0, s.waves.k, s.waves.omega, s.waves.direction, 0.0});
  for (int i = 0; i < m.marker_count; ++i)
    s.markers.push_back(y.segment<3>(marker_offset_ + 3 * i));
  s.wave_frequency_hz = m.wave_spec.frequency_hz;
  s.wave_amplitude = m.waves.amplitude();
  s.clutch_torque = m.pto.type == PtoType::Hysteresis ? m.pto.torque : 0.0;
  s.pto_power = s.pendulum ? -torque * y[L::ETA_DOT] : 0.0;
  s.energy_absorbed = y[L::E_PTO];
  s.mean_power = t > 0 ? y[L::E_PTO] / t : 0.0;
  s.hydro_model = hydro_->name();
  hydro_->fill_snapshot(kin, n_hydro_ ? y.data() + L::HYDRO : nullptr, s);
  return s;
}

}  // namespace bs
