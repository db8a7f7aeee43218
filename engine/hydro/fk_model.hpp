// The "froude-krylov" hydro model: the hull panels clipped each evaluation at the incident wave
// surface z = eta0(x, y, t) at the current pose; body-exact hydrostatic + Froude-Krylov pressure
// (eq. 4.16 without the disturbance potentials) integrated on the wet part; infinite-frequency
// added mass of the wetted hull from source panels with phi = 0 on the local free-surface plane
// (eq. 4.17, on the left-hand side, refreshed every hydro.added_mass_interval steps) with its
// Kirchhoff (rotational coupling) force -C_A(nu) nu and the momentum change of a changing added
// mass -(dA/dt) nu (hydro.added_mass_rate); linear radiation damping -B (nu - mean nu) in
// inertial axes (nu: inertial velocity; its slow mean from a low-pass in the state); viscous
// drag (drag.hpp). With a database (hydro.database): B(w), A(w) - A(inf) and the scattering
// excitation at the wave frequency (FkOptions). Wave memory is the cummins and BIM models'.
// docs/physics.md "Froude-Krylov model"; registered by hydro/register.cpp. Checked against:
// hydrostatics, added mass and FK tests (tests/hydro), Case III free decay and regular-wave
// response (tests/hydro/fk_model_test.cpp).
#pragma once

#include <memory>

#include "hydro/added_mass.hpp"
#include "hydro/clip.hpp"
#include "hydro/drag.hpp"
#include "hydro/froude_krylov.hpp"
#include "hydrodb/database.hpp"
#include "physics/hydro_model.hpp"
#include "physics/model.hpp"
#include "scene/snapshot.hpp"

namespace bs::hydro {

struct FkOptions {
  double rho = 1000, g = 9.81;
  IncidentPressureOptions pressure;
  DragOptions drag;
  Mat6 damping = Mat6::Zero();  // inertial axes, about the origin
  // Time constant (s) of the second-order low-pass whose output, the slow mean of the inertial
  // velocity, the damping does not act on (0: the damping acts on the whole velocity).
  double damping_mean_time = 0;
  int added_mass_interval = 1;  // steps; 0 = once
  bool tangent_plane = true;    // phi = 0 plane: local tangent of eta0 (else z = 0)
  bool added_mass_rate = true;  // -(dA/dt) nu from the last three added-mass samples
  double far_factor = 3.0;
  // From a database (hydro.database), the linear parts a Froude-Krylov model lacks, at the wave
  // frequency: the added mass A(w) - A(inf) (inertial axes, about the origin; the model's own
  // wetted-hull A(inf) stays) and the scattering excitation X - X_FK per wave component.
  Mat6 added_mass_increment = Mat6::Zero();
  std::vector<hydrodb::Vec6c> scattering;
  // ... and, with hydro.fk_drift = "database", the disturbance's part of its mean drift
  // coefficient per wave component (the whole less its Froude-Krylov part, which this model
  // integrates itself).
  std::vector<Vec6> drift;
  static FkOptions from(const Model& m);
};

class FroudeKrylovModel final : public HydroModel {
 public:
  explicit FroudeKrylovModel(const Model& m);
  FroudeKrylovModel(const Model& m, geom::PanelMesh hull, const FkOptions& opt);
  std::string name() const override { return "froude-krylov"; }
  std::vector<LoadPart> load_parts() const override;
  // Own state (zero time derivative; a saved State reproduces the run bit for bit): the current
  // added mass (36, column-major), the accepted-step counter, the two earlier added-mass samples
  // and the times of all three, and how many samples there are (for dA/dt).
  // The last 12 entries: the two stages of the low-pass of the inertial velocity (V, W) whose
  // output the damping leaves alone (non-zero derivatives; FkOptions::damping_mean_time), then
  // the two stages of the low-pass of the horizontal position, where the scattering excitation's
  // phase is taken (as the cummins model's).
  static constexpr int kPrev = 37, kPrev2 = 73, kTimes = 109, kSamples = 112, kMean1 = 113,
                       kMean2 = 119, kSlow1 = 125, kSlow2 = 127;
  int state_size() const override { return 129; }
  // The damping wrench (inertial axes, about the origin) for inertial velocity nu and its slow
  // mean (ignored when the damping acts on the whole velocity).
  Vec6 damping_wrench(const Vec6& nu, const Vec6& mean) const;
  void initial_state(double* y) const override;
  void evaluate(const BodyKinematics& body, const double* y, HydroOutput& out,
                double* ydot) override;
  void on_step_accepted(const BodyKinematics& body, double* y) override;
  void fill_snapshot(const BodyKinematics& body, const double* y,
                     FrameSnapshot& snap) const override;

  // Added mass (body frame, about the origin) of the wetted hull at this pose and time.
  AddedMassResult compute_added_mass(const BodyKinematics& body) const;
  const geom::PanelMesh& hull() const { return hull_; }
  const WetSurface& last_wet_surface() const { return wet_; }
  int added_mass_updates() const { return updates_; }

 private:
  void wet_surface(const BodyKinematics& body, WetSurface& wet) const;
  // dA/dt at time t: the derivative of the parabola through the last three samples (a line
  // through two; zero with one).
  struct AddedMassAt {
    Mat6 value, rate;
  };
  // The added mass and its rate at t from the last samples in the state y.
  AddedMassAt added_mass_at(const double* y, double t) const;

  Waves waves_;
  BodyKinematics init_;
  geom::PanelMesh hull_;  // body frame
  CurvedHull curved_;
  mutable FacePairCache cache_;  // direct influences of uncut faces (pose-invariant)
  FkOptions opt_;
  Mat6 A_ = Mat6::Zero();  // used when evaluate() is called without a state (tools, tests)
  bool have_A_ = false;
  int updates_ = 0;
  WetSurface wet_;
  mutable std::vector<Vec3> pts_;
};

}  // namespace bs::hydro
