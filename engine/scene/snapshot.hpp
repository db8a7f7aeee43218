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

// Incident wave description: enough for the renderer to evaluate eta0 anywhere (horizon): a list
// of components eta = sum a_i cos(k_i d_i . x - w_i t + phase_i) (one for a regular wave), and
// the reference wave (the regular wave, or an irregular sea's peak wave number, frequency and
// mean direction, amplitude Hs / 2) that sizes the drawn grids and the colour scale.
struct WaveDescriptor {
  struct Component {
    double amplitude = 0;  // already multiplied by the start ramp at this time
    double k = 1, omega = 1;
    Vec2 direction = Vec2(1, 0);
    double phase = 0;
    double arg(double x, double y, double t) const {
      double a = k * (direction.x() * x + direction.y() * y) - omega * t;
      if (phase != 0) a += phase;
      return a;
    }
  };
  std::vector<Component> components;
  double amplitude = 0;  // reference amplitude, ramped
  double k = 1, omega = 1;
  Vec2 direction = Vec2(1, 0);
  double t = 0;
  double elevation(double x, double y) const {
    double e = 0;
    for (size_t i = 0; i < components.size(); ++i) {
      const Component& c = components[i];
      const double v = c.amplitude * std::cos(c.arg(x, y, t));
      e = i == 0 ? v : e + v;
    }
    return e;
  }
  Vec2 gradient(double x, double y) const {
    Vec2 g = Vec2::Zero();
    for (size_t i = 0; i < components.size(); ++i) {
      const Component& c = components[i];
      const Vec2 v = -c.amplitude * c.k * std::sin(c.arg(x, y, t)) * c.direction;
      g = i == 0 ? v : Vec2(g + v);
    }
    return g;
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
  std::vector<double> source_strength;  // strength of each node's source (m/s; may be empty)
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
