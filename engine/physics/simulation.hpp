// A run: immutable Model + mutable State + workspace. Integrates the
// 7-DOF dynamics, the hydro model's own state and the tracer markers with AB4 (RK4 start) or RK4,
// handles clutch stick/slip as a hybrid system with located switching times, and gives the
// state at any time inside the last step by cubic Hermite interpolation (exact-time sampling).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "physics/clutch.hpp"
#include "physics/dynamics.hpp"
#include "physics/hydro_model.hpp"
#include "physics/model.hpp"
#include "scene/snapshot.hpp"

namespace bs {

// Everything that changes during a run. Saving and restoring a State reproduces a run exactly
// (the AB4 history is part of it).
struct State {
  double t = 0;
  VecX y;  // packed integration vector, layout in StateLayout
  ClutchMode mode = ClutchMode::Free;
  int slip_dir = 0;           // +1 / -1 while slipping
  std::vector<VecX> history;  // derivatives at the last grid points, newest (= now) last
  double pto_torque = 0;      // PTO torque at the current state
  HydroOutput hydro_now;      // the hydro model's output at the current state (with history)
  long step = 0;
  std::shared_ptr<const HydroMemo> hydro_memo;  // the hydro model's memory (HydroModel::memo)
};

// Offsets into State::y.
struct StateLayout {
  static constexpr int X = 0, Q = 3, V = 7, W = 10, ETA = 13, ETA_DOT = 14, E_PTO = 15, W_EXT = 16,
                       W_HYDRO = 17, W_DAMP = 18, HYDRO = 19;
};

// One sampled output row (all quantities at exactly time t).
struct Sample {
  double t = 0;
  Vec3 position = Vec3::Zero();
  Quat q = Quat::Identity();
  Vec3 euler = Vec3::Zero();  // roll, pitch, yaw (3-2-1)
  Vec3 v = Vec3::Zero(), w = Vec3::Zero();
  double eta7 = 0, eta7_dot = 0;
  double pto_torque = 0, pto_power = 0, energy_absorbed = 0;
  double work_external = 0, work_hydro = 0, work_damping = 0;
  double mechanical_energy = 0;  // kinetic + gravitational potential of hull and pendulum (J)
  double wave_elevation = 0;
  std::vector<Vec3> markers;
  // Time integral of each load part's force (inertial x, y, z; N s), in the order of
  // Simulation::load_parts(): window means are differences of these over the window.
  std::vector<double> impulse;
  Vec3 momentum = Vec3::Zero();  // linear momentum of hull + pendulum (inertial, kg m/s)
};

// The one interpolation of recorded samples, every field linear in time (the orientation by
// slerp) - the window ends of a summary from recorded samples (a saved explorer run, a
// session's summary) come from it (sample.cpp; its test sets every column of the column table).
Sample interpolate_sample(const Sample& a, const Sample& b, double t);
// The samples (by time) at t: interpolated between the two around it; the first or the last
// outside them; an empty Sample when there are none.
Sample interpolate_samples(const std::vector<Sample>& s, double t);

class Simulation {
 public:
  explicit Simulation(std::shared_ptr<const Model> model);
  // With a hydro model supplied by the caller (tests, custom models).
  Simulation(std::shared_ptr<const Model> model, std::unique_ptr<HydroModel> hydro);
  ~Simulation();

  const Model& model() const { return *model_; }
  // The state after the last accepted step (its hydro memo taken now for a lazy_memo model).
  const State& state() const {
    if (memo_stale_) refresh_memo();
    return state_;
  }
  // Continue from a State of this run (saved earlier): bit for bit the same continuation. The
  // hydro model rebuilds what it keeps besides the State (HydroModel::restore).
  void set_state(const State& s);
  // Continue from the State of a run of another Model (a live parameter change): the multistep
  // history restarts and the clutch mode is re-evaluated for this model's PTO (slipping stays
  // slipping; locked stays locked only if the holding torque is within the new limit).
  void adopt_state(State s);
  HydroModel& hydro() { return *hydro_; }
  const Dynamics& dynamics() const { return dyn_; }
  double time() const { return state_.t; }
  double dt() const { return dt_; }

  // Advance one solver step (possibly split at clutch switching times). A non-finite number
  // anywhere in the new state stops the run at once: ModelError with the time, the state
  // component and the parameter most likely to blame; the state before the step is kept.
  void step();
  // Step until time() >= t_end - eps; calls on_sample(sample_at(k / rate)) for every k / rate
  // up to t_end not yet emitted (consecutive calls with the same rate continue the sequence;
  // the first call starts after time(), or at it when include_start). rate <= 0: no samples.
  void advance_to(double t_end, double rate, const std::function<void(const Sample&)>& on_sample,
                  bool include_start = false);

  // The state at time t inside the last accepted step (or now), interpolated.
  Sample sample_at(double t) const;
  Sample sample_now() const;
  // Render snapshot at time t inside the last step (same interpolation).
  FrameSnapshot snapshot_at(double t) const;

  // Helpers on packed vectors.
  BodyKinematics kinematics(double t, const VecX& y) const;
  double clutch_torque_needed(double t, const VecX& y);  // torque that would hold eta7_dot = 0

  // Mechanical energy of hull + pendulum (kinetic + gravitational potential).
  double mechanical_energy(const VecX& y) const;

  // The parts of the force budget whose impulses the State integrates: the hydro model's parts
  // (HydroModel::load_parts), then "added_mass_inertia" (-A nu_dot, the acceleration part of the
  // hydrodynamic load), "external" and "gravity". The applied ones add up to the rate of change
  // of the linear momentum of hull and pendulum.
  const std::vector<LoadPart>& load_parts() const { return parts_; }

  // Work counters since construction (benchmarks, tests): accepted steps, hydro model
  // evaluations, located clutch events, derivatives taken with interpolated loads.
  struct Counters {
    long steps = 0, evaluations = 0, events = 0, interpolated = 0;
  };
  const Counters& counters() const { return counters_; }
  // Whether loads are interpolated inside event steps (solver.event_hydro resolved).
  bool interpolates_events() const { return interpolate_events_; }

 private:
  struct Segment {
    double t0, t1;
    VecX y0, f0, y1, f1;
    double torque0, torque1;
  };
  struct Eval {
    VecX f;
    double pto_torque = 0;
    double hold_torque = 0;
    HydroOutput hydro;  // the hydro model's output used in f
  };
  // The hydro model's output (and state rates) inside a step taken linearly in time between two
  // evaluations a (at t0) and b (at t1) instead of evaluated; t1 == t0: held at a.
  struct HydroHold {
    double t0 = 0, t1 = 0;
    const Eval* a = nullptr;
    const Eval* b = nullptr;
  };
  // Sets hold_ for the lifetime of the guard (none when `on` is false).
  class HoldScope {
   public:
    HoldScope(Simulation& s, const HydroHold& h, bool on) : s_(s), prev_(s.hold_) {
      if (on) s_.hold_ = &h;
    }
    ~HoldScope() { s_.hold_ = prev_; }

   private:
    Simulation& s_;
    const HydroHold* prev_;
  };

  void init();
  Eval derivative(double t, const VecX& y, const ClutchState& c);
  // k1: the derivative at (t, y) in mode c when known (saves an evaluation), else null.
  VecX rk4(double t, const VecX& y, double h, const ClutchState& c, const VecX* k1 = nullptr);
  // The hydro output at time t under hold_ (interpolated), with the model's state rates.
  void held_hydro(double t, HydroOutput& out, double* ydot) const;
  // A step without usable AB4 history when loads are interpolated: RK4 with the hydro output
  // held at e0, one evaluation at the predicted end, RK4 again with the output interpolated
  // between e0 and it, and the evaluation at the corrected end (returned in e1).
  VecX restart_step(double t, const VecX& y, const Eval& e0, double h, const ClutchState& c,
                    Eval& e1);
  // One step from (t, y) to t + h in mode c: AB4 when the history allows, else RK4.
  VecX propose(double t, const VecX& y, double h, const ClutchState& c, bool full_step,
               const VecX* k1 = nullptr);
  // Locate the clutch event inside (t, t + h] (ys holds the step's end on entry); returns the
  // time from t and, in ys and es, the state and derivative there.
  double locate_switch(double t, const VecX& y, const Eval& e0, double h, const Eval& e1,
                       const ClutchState& c, VecX& ys, Eval& es);
  // The mode after the event at (t, y) and the derivative there.
  ClutchState switch_mode(double t, VecX& y, const ClutchState& c, const Eval& at_switch);
  void normalize(VecX& y) const;
  // Throws the ModelError of step() when y (the state at the step's end t) is not finite.
  void check_finite(double t, const VecX& y) const;
  std::string component_name(int i) const;
  void apply_prescribed(double t, VecX& y) const;
  VecX interpolate(double t, double* torque) const;
  Sample make_sample(double t, const VecX& y, double torque) const;
  void commit(double t0, const VecX& y0, const Eval& e0, double t1, const VecX& y1, const Eval& e1);

  std::shared_ptr<const Model> model_;
  std::unique_ptr<HydroModel> hydro_;
  Dynamics dyn_;
  ClutchPolicy clutch_;
  State state_;
  mutable bool memo_stale_ = false;  // state_.hydro_memo not yet taken (HydroModel::lazy_memo)
  void refresh_memo() const;
  void take_memo();  // after an accepted step: the memo now, or marked stale
  double dt_;
  int n_hydro_ = 0, marker_offset_ = 0, impulse_offset_ = 0, n_ = 0;
  std::vector<LoadPart> parts_;
  int n_model_parts_ = 0;
  std::vector<Segment> segments_;    // pieces of the last accepted step
  bool interpolate_events_ = false;  // solver.event_hydro resolved for this model
  const HydroHold* hold_ = nullptr;  // set while loads are interpolated (HoldScope)
  Counters counters_;
  double sample_rate_ = 0;
  long next_k_ = -1;
};

}  // namespace bs
