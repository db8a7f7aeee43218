// The one interface through which every hydrodynamic model talks to the 7-DOF dynamics. A model
// receives body kinematics and time (and, if it has one,
// its own continuous state, e.g. free-surface unknowns) and returns a wrench plus an added-mass
// matrix that the dynamics moves to the left-hand side. Models never touch the rigid-body state.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace bs {

struct Model;
struct FrameSnapshot;

// Body kinematics handed to hydrodynamics. Body frame = hull frame; origin = body origin.
struct BodyKinematics {
  double t = 0;
  Vec3 position = Vec3::Zero();  // body origin, inertial
  Quat orientation = Quat::Identity();
  Mat3 R = Mat3::Identity();  // body -> inertial
  Vec3 v = Vec3::Zero();      // body-frame velocity of the origin (u, v, w)
  Vec3 w = Vec3::Zero();      // body-frame angular velocity (p, q, r)
};

// A named part of a model's hydrodynamic load, for the force budget of a run (summary.json
// "load_means"). Applied parts add up to HydroOutput::wrench; the others are diagnostics the
// model computes without applying them (e.g. a far-field drift force, a dropped quadratic term).
struct LoadPart {
  std::string name;
  bool applied = true;
  std::string meaning;  // one line for the docs and the summary
};

struct HydroOutput {
  // Force and moment about the body origin, body frame: everything except -A * nudot.
  Vec6 wrench = Vec6::Zero();
  // Added mass (body frame, about the body origin) moved to the left-hand side.
  Mat6 added_mass = Mat6::Zero();
  // Parts of the wrench, for energy bookkeeping and diagnostics (all body frame).
  Vec6 wrench_hydrostatic = Vec6::Zero();
  Vec6 wrench_froude_krylov = Vec6::Zero();
  Vec6 wrench_damping = Vec6::Zero();  // radiation damping and viscous drag
  // The parts of load_parts(), in its order (body frame, about the body origin); may be left
  // empty by models without a budget.
  std::vector<Vec6> parts;
  double wetted_area = 0;
  double displaced_volume = 0;
};

// Hull motion imposed by a model that does not integrate the hull (Ch. 2 "prescribed" model).
struct PrescribedMotion {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
  Vec3 v = Vec3::Zero(), w = Vec3::Zero();          // body-frame velocities
  Vec3 v_dot = Vec3::Zero(), w_dot = Vec3::Zero();  // body-frame derivatives of v and w
};

// What a model remembers between steps besides its part of the state vector (e.g. the BIM's
// added-mass history and its linear solver's stored factorization), as an immutable value the
// State carries (State::hydro_memo). Models define their own subclass.
struct HydroMemo {
  virtual ~HydroMemo() = default;
};

class HydroModel {
 public:
  virtual ~HydroModel() = default;
  virtual std::string name() const = 0;

  // The parts HydroOutput::parts carries (names unique within the model).
  virtual std::vector<LoadPart> load_parts() const { return {}; }

  // Size of the model's own continuous state (integrated with the body; 0 for most models).
  virtual int state_size() const { return 0; }
  virtual void initial_state(double* /*y*/) const {}

  // Evaluate loads. `y` and `ydot` have state_size() entries (may be null when 0).
  virtual void evaluate(const BodyKinematics& body, const double* y, HydroOutput& out,
                        double* ydot) = 0;

  // Called once after every accepted step (caches, grid moves); default does nothing.
  virtual void on_step_accepted(const BodyKinematics& /*body*/, double* /*y*/) {}

  // State honesty (docs/architecture.md "Model, state, workspace"): everything that affects the
  // next step is either in the State or rebuilt from it. memo() is taken after every accepted
  // step and stored in the State; restore() gets the pose and state vector of that step and its
  // memo (null, or another model's: start afresh) when a State is set, and rebuilds every cache
  // from them, so that a restored State continues bit for bit.
  virtual std::shared_ptr<const HydroMemo> memo() const { return nullptr; }
  // True when memo() depends only on what on_step_accepted() recorded (not on evaluations
  // since): the Simulation then takes it only when a State is asked for, not after every step.
  virtual bool lazy_memo() const { return false; }
  virtual void restore(const BodyKinematics& /*body*/, const double* /*y*/,
                       const HydroMemo* /*memo*/) {}

  // An evaluation costs far more than the rigid-body dynamics (it solves a field problem, e.g.
  // the weak-scatterer BIM): with solver.event_hydro = auto the solver then interpolates the
  // model's output inside steps with clutch events instead of evaluating it at every event
  // probe and RK4 stage (docs/physics.md "Clutch events with interpolated hydrodynamics").
  virtual bool expensive() const { return false; }

  // Models that impose the hull motion instead of integrating it.
  virtual bool prescribes_hull() const { return false; }
  virtual PrescribedMotion prescribed(double /*t*/) const { return {}; }

  // Add model-specific data (free-surface nodes, wetted panels) to a render snapshot.
  virtual void fill_snapshot(const BodyKinematics& /*body*/, const double* /*y*/,
                             FrameSnapshot& /*snap*/) const {}
};

}  // namespace bs
