// A plain, GL-free description of one frame. The engine fills it;
// the renderer only reads it; recorded runs store what is needed to rebuild it.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace bs {

// Triangle mesh in the body frame (hull surface for drawing).
struct SurfaceMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Incident wave description: enough for the renderer to evaluate eta0 anywhere (horizon).
struct WaveDescriptor {
  double amplitude = 0;  // already multiplied by the start ramp at this time
  double k = 1, omega = 1;
  Vec2 direction = Vec2(1, 0);
  double t = 0;
  double elevation(double x, double y) const {
    return amplitude * std::cos(k * (direction.x() * x + direction.y() * y) - omega * t);
  }
};

// The free-surface source mesh: nodes on the incident surface, Rankine source points above
// them, and the disturbance fields (zero for models without a free-surface solution).
struct FreeSurfaceSnapshot {
  int nx = 0, ny = 0;                   // structured grid size when > 0 (row-major, x fastest)
  std::vector<Vec3> nodes;              // collocation nodes (inertial)
  std::vector<Vec3> sources;            // desingularized source points (inertial)
  std::vector<double> disturbance_eta;  // disturbance elevation at the nodes
  std::vector<double> disturbance_phi;  // disturbance potential at the nodes
  std::vector<std::array<int, 3>> triangles;  // connectivity of nodes (for drawing)
};

struct WettedPanel {
  std::vector<Vec3> polygon;  // inertial
  double pressure = 0;        // Pa, total at the centroid
};

struct FrameSnapshot {
  double t = 0;
  // Hull pose.
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
  std::shared_ptr<const SurfaceMesh> hull;  // body frame
  double hull_radius = 0.25;
  // Pendulum, inertial positions.
  bool pendulum = false;
  Vec3 pendulum_pivot = Vec3::Zero();
  Vec3 pendulum_bob = Vec3::Zero();
  Vec3 pendulum_axis = Vec3::UnitZ();  // unit normal of the pendulum plane
  double pendulum_mass = 0;
  double eta7 = 0, eta7_dot = 0;
  // Waves, free surface, markers, wetted panels.
  WaveDescriptor waves;
  FreeSurfaceSnapshot free_surface;
  std::vector<Vec3> markers;
  std::vector<WettedPanel> wetted;
  // HUD numbers.
  double wave_frequency_hz = 0;
  double wave_amplitude = 0;
  double clutch_torque = 0;
  double pto_power = 0;
  double mean_power = 0;
  double energy_absorbed = 0;
  std::string hydro_model;
};

}  // namespace bs
