// The "cummins" hydro model: Cummins' equation from a frequency-domain database of the hull
// (hydro.database, a BEMIO .h5 file, e.g. from `buoyscope bem`):
//   (M + A_inf) x'' = -int_0^t K(t - s) x'(s) ds + F_exc(t) + F_restoring + F_drift + F_drag,
// radiation and excitation linear about the mean position, inertial axes, about the body origin:
//   - A_inf on the left-hand side (rotated into body axes at the current pose);
//   - radiation memory: the convolution of K(t) (truncated where |K| stays below
//     hydro.cummins.irf_tolerance of its peak) with the inertial velocity (V, W) of the origin,
//     trapezoidal over the accepted steps kept in the model's state and the current velocity;
//   - excitation Re{sum_c X(w_c, beta) a_c r(t) e^{i (w_c t - k_c d . x_slow - phase_c)}}: the
//     database's total X (restoring "linear", "calm") or its scattering part X - X_FK with the
//     Froude-Krylov pressure body exact ("wave"); x_slow: the horizontal position low-passed
//     (hydro.damping_mean_time), so a drifting body meets the waves at its encounter
//     frequency without a wave-frequency phase modulation;
//   - restoring (hydro.cummins.restoring): "linear" static buoyancy - C_b xi (C without the
//     weight's terms, which the dynamics has exactly), "calm" body-exact hydrostatics on the
//     wetted hull below z = 0 (default), "wave" body-exact hydrostatics and Froude-Krylov
//     pressure on the hull clipped at the incident surface (WEC-Sim's nonlinear hydro);
//   - mean drift (hydro.cummins.drift = "database"): A^2 c(w) along the waves for a regular sea,
//     Newman's approximation 2 sgn(c) (sum_c a_c sqrt|c(w_c)| cos th_c)^2 for an irregular one,
//     c the database's free-body near-field coefficient (the fixed body's when it has no other);
//   - viscous drag as the panel models (hydro.drag_*; hydro.cummins.drag).
// docs/physics.md "Cummins model"; checked against the froude-krylov and weak-scatterer models
// at small amplitude and against its own database (tests/hydro/cummins_model_test.cpp).
#pragma once

#include <memory>
#include <string>

#include "hydro/clip.hpp"
#include "hydro/drag.hpp"
#include "hydro/froude_krylov.hpp"
#include "hydrodb/database.hpp"
#include "physics/hydro_model.hpp"
#include "physics/model.hpp"
#include "scene/snapshot.hpp"

namespace bs::hydro {

// Per wave component of `waves`: the database's excitation X(w_c, beta_c) (its scattering part
// X - X_FK when `scattering_only`), turned to the component's direction for a body of
// revolution; InputError (prefixed `what`) for a direction or regular frequency it lacks.
std::vector<hydrodb::Vec6c> component_excitation(const hydrodb::HydroDatabase& db,
                                                 const Waves& waves, bool scattering_only,
                                                 const std::string& what);
// Re{sum_c X_c a_c r(t) e^{i (w_c t - k_c d_c . slow - phase_c)}}: inertial axes, about the
// body origin; `slow` the low-passed horizontal position.
Vec6 linear_excitation(const std::vector<hydrodb::Vec6c>& x_c, const Waves& waves, double t,
                       const Vec2& slow);

// Per wave component: the database's mean drift coefficient at (w_c, beta_c) (the free body's,
// the fixed body's when it has none), less its Froude-Krylov part when `disturbance_only` (for a
// model that integrates the incident pressure on the wetted hull itself); InputError (prefixed
// `what`, naming `option` to turn it off) when the database lacks what is needed.
std::vector<Vec6> component_drift(const hydrodb::HydroDatabase& db, const Waves& waves,
                                  bool disturbance_only, const std::string& what,
                                  const std::string& option);
// The mean drift force of those coefficients at t: regular waves A^2 r^2 c, irregular Newman's
// approximation (surge, sway, yaw), inertial axes.
Vec6 drift_force(const std::vector<Vec6>& c, const Waves& waves, double t, const Vec2& slow);

enum class Restoring { Linear, Calm, Wave };

class CumminsModel final : public HydroModel {
 public:
  explicit CumminsModel(const Model& m);
  CumminsModel(const Model& m, hydrodb::HydroDatabase db);
  // The model's parameters (hydro.cummins.*), group "hydro-model:cummins".
  static void declare_params(ParamTable& t);
  std::string name() const override { return "cummins"; }
  std::vector<LoadPart> load_parts() const override;
  int state_size() const override { return 4; }
  void initial_state(double* y) const override;
  // The wetted panels the model integrates (clipped at the incident surface for "wave", at
  // z = 0 otherwise) with the pressure it puts on them (hydrostatic, and incident for "wave").
  void fill_snapshot(const BodyKinematics& body, const double* y,
                     FrameSnapshot& snap) const override;
  void evaluate(const BodyKinematics& body, const double* y, HydroOutput& out,
                double* ydot) override;
  void on_step_accepted(const BodyKinematics& body, double* y) override;
  // The radiation history (the accepted steps' velocities) is the model's own, not integrated:
  // the memo carries it and is taken only when a State is asked for (lazy_memo).
  std::shared_ptr<const HydroMemo> memo() const override;
  void restore(const BodyKinematics& body, const double* y, const HydroMemo* memo) override;
  bool lazy_memo() const override { return true; }
  const hydrodb::HydroDatabase& database() const { return db_; }
  double irf_duration() const { return k_t_.empty() ? 0.0 : k_t_.back(); }

  // The database file named by hydro.database, resolved beside the scenario file.
  static std::string database_path(const Model& m);

  // State layout: the slow horizontal position (two low-pass stages of x, y).
  static constexpr int kSlow1 = 0, kSlow2 = 2;

 private:
  Vec6 memory_force(double t, const Vec6& nu) const;
  void fresh_history();
  Vec6 excitation(double t, const Vec2& slow) const;
  Vec6 drift(double t, const Vec2& slow) const;
  Vec6 linear_restoring(const BodyKinematics& b) const;
  Mat6 kernel(double s) const;  // K(s), linear in the truncated table; 0 beyond it

  hydrodb::HydroDatabase db_;
  Waves waves_;
  Waves calm_;  // no waves: the hydrostatic pressure alone (restoring "calm")
  geom::PanelMesh hull_;
  Restoring restoring_ = Restoring::Wave;
  bool drift_ = false, drag_on_ = true;
  DragOptions drag_;
  IncidentPressureOptions pressure_;
  double rho_ = 1000, g_ = 9.81, mean_time_ = 0;
  std::vector<double> k_t_;
  std::vector<Mat6> k_;
  // K at the lags j dt of the solver's steps (the convolution at a step time reads these, not
  // the interpolation), and the entries of K that are not zero at any lag (a body of revolution
  // has 10 of 36).
  double grid_dt_ = 0;
  std::vector<Mat6> k_grid_;
  std::vector<std::pair<int, int>> k_entries_;
  int capacity_ = 0;
  // The ring of the accepted steps' (t, V, W) (inertial), newest at head_, count_ filled.
  std::vector<double> ring_;
  int head_ = 0, count_ = 0;
  // Per wave component: the database's excitation (total or scattering) and drift coefficient.
  std::vector<hydrodb::Vec6c> x_c_;
  std::vector<Vec6> drift_c_;
  // Linear restoring: buoyancy at rest (about the origin) and C without the weight's terms.
  Vec6 static_buoyancy_ = Vec6::Zero();
  Mat6 c_buoyancy_ = Mat6::Zero();
  Vec3 rest_ = Vec3::Zero();
  Vec3 init_position_ = Vec3::Zero();
  Vec6 init_nu_ = Vec6::Zero();  // inertial velocity at t = 0: the history's first sample
  mutable std::vector<Vec3> pts_;
  WetSurface wet_;
};

}  // namespace bs::hydro
