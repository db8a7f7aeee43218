// The immutable model of a run: every parameter resolved into typed
// values, built once from a validated Scenario, passed as const for the whole run.
#pragma once

#include <memory>
#include <string>

#include "core/params.hpp"
#include "core/types.hpp"
#include "geometry/hull.hpp"
#include "physics/sea_state.hpp"
#include "physics/waves.hpp"

namespace bs {

enum class PtoType { Hysteresis, Linear, None };
enum class Integrator { AB4, RK4 };

struct HullProps {
  std::string shape;  // "hemisphere" | "mesh"
  double radius = 0.25, freeboard = 0.1;
  std::string file;
  double mass = 0;
  Vec3 cg = Vec3::Zero();
  Mat3 inertia_cg = Mat3::Zero();  // about the CG, body axes
  // The hull's panels (hydro models) and drawn triangles (snapshots), built once from [hull].
  std::shared_ptr<const geom::HullPanels> geometry;
};

struct PendulumProps {
  bool enabled = true;
  double mass = 1.0, arm = 0.2;
  Vec3 pivot = Vec3::Zero();
  double plane_angle = 0;         // rad
  Mat3 plane = Mat3::Identity();  // Rx(plane_angle)
  double initial_angle = 0, initial_rate = 0;

  // r_m = pivot + arm * Rx(plane) [cos e, sin e, 0] and its derivatives in eta7.
  Vec3 position(double eta7) const;
  Vec3 d_position(double eta7) const;
  Vec3 axis() const { return plane.col(2); }  // plane normal, body frame
};

struct PtoProps {
  PtoType type = PtoType::Hysteresis;
  double torque = 0, damping = 0;
};

struct ExternalLoad {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  double omega = 0;
  // A soft horizontal mooring at the body origin: F = -k (X - anchor) - c V (inertial, x and
  // y), e.g. to hold a hull against its mean drift force (then the mean spring force measures
  // it). anchor = the initial position.
  double mooring_stiffness = 0, mooring_damping = 0;
  Vec2 anchor = Vec2::Zero();
  bool active() const {
    return force.squaredNorm() + moment.squaredNorm() > 0 || mooring_stiffness > 0 ||
           mooring_damping > 0;
  }
  // The prescribed load F cos(w t), M cos(w t) (body frame).
  Vec6 at(double t) const;
  // Everything at time t for the body at `position` with rotation R (body -> inertial) and
  // body-frame velocity v (body frame, about the body origin).
  Vec6 at(double t, const Vec3& position, const Mat3& R, const Vec3& v) const;
};

struct Model {
  Scenario params;
  std::string source;  // scenario file path (for messages)
  double gravity = 9.81, rho = 1000, depth = INFINITY;
  WaveSpec wave_spec;
  SeaStateInfo sea;  // how an irregular sea was built (type "regular"/"none" otherwise)
  Waves waves;
  HullProps hull;
  PendulumProps pendulum;
  PtoProps pto;
  ExternalLoad external;
  std::string hydro_model;
  double pitch_phase_lag = 0;  // rad, prescribed model
  // Initial state.
  Vec3 init_position = Vec3::Zero(), init_euler = Vec3::Zero(), init_velocity = Vec3::Zero(),
       init_angular_velocity = Vec3::Zero();
  bool init_at_equilibrium = false;  // init_position.z is the computed equilibrium heave
  // Solver and output.
  double duration = 0, dt = 0, output_rate = 20;
  Integrator integrator = Integrator::AB4;
  // solver.event_hydro: the loads inside event steps evaluated, interpolated, or interpolated
  // only for an expensive model (auto).
  enum class EventHydro { Auto, Evaluated, Interpolated };
  EventHydro event_hydro = EventHydro::Auto;
  std::string output_dir;
  // Tracer markers.
  int marker_count = 0;
  double marker_spacing = 0.2;
  Vec2 marker_start = Vec2::Zero();

  double total_mass() const { return hull.mass + (pendulum.enabled ? pendulum.mass : 0.0); }

  // Validates cross-parameter rules; throws InputError naming the keys. `previous`: a model of
  // the same run whose hull geometry is reused when every [hull] value is unchanged (a live
  // parameter change does not read a mesh file again).
  static Model build(const Scenario& params, const std::string& source = "scenario",
                     const Model* previous = nullptr);
};

// Quaternion from roll, pitch, yaw (3-2-1: R = Rz(yaw) Ry(pitch) Rx(roll)) and back.
Quat quat_from_euler(double roll, double pitch, double yaw);
Vec3 euler_from_quat(const Quat& q);

}  // namespace bs
