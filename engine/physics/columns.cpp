// The time-series column table; see columns.hpp.
#include "physics/columns.hpp"

namespace bs {

const std::vector<Column>& sample_columns() {
  using S = const Sample&;
  static const std::vector<Column> c = {
      {"t", "s", "simulated time", [](S s) { return s.t; }},
      {"x", "m", "body origin position x (inertial)", [](S s) { return s.position.x(); }},
      {"y", "m", "body origin position y (inertial)", [](S s) { return s.position.y(); }},
      {"z", "m", "body origin position z (inertial, up)", [](S s) { return s.position.z(); }},
      {"qw", "", "orientation quaternion w (body to inertial)", [](S s) { return s.q.w(); }},
      {"qx", "", "orientation quaternion x", [](S s) { return s.q.x(); }},
      {"qy", "", "orientation quaternion y", [](S s) { return s.q.y(); }},
      {"qz", "", "orientation quaternion z", [](S s) { return s.q.z(); }},
      {"roll", "rad", "roll (3-2-1 Euler angles)", [](S s) { return s.euler.x(); }},
      {"pitch", "rad", "pitch (3-2-1 Euler angles)", [](S s) { return s.euler.y(); }},
      {"yaw", "rad", "yaw (3-2-1 Euler angles)", [](S s) { return s.euler.z(); }},
      {"u", "m/s", "velocity of the body origin, body x", [](S s) { return s.v.x(); }},
      {"v", "m/s", "velocity of the body origin, body y", [](S s) { return s.v.y(); }},
      {"w", "m/s", "velocity of the body origin, body z", [](S s) { return s.v.z(); }},
      {"p", "rad/s", "angular velocity, body x", [](S s) { return s.w.x(); }},
      {"q", "rad/s", "angular velocity, body y", [](S s) { return s.w.y(); }},
      {"r", "rad/s", "angular velocity, body z", [](S s) { return s.w.z(); }},
      {"eta7", "rad", "pendulum angle relative to the hull (0 = arm along body +x)",
       [](S s) { return s.eta7; }},
      {"eta7_dot", "rad/s", "pendulum rate relative to the hull", [](S s) { return s.eta7_dot; }},
      {"pto_torque", "N m", "PTO torque on the pendulum (relative to the hull)",
       [](S s) { return s.pto_torque; }},
      {"pto_power", "W", "power absorbed by the PTO, -pto_torque * eta7_dot",
       [](S s) { return s.pto_power; }},
      {"energy_absorbed", "J", "energy absorbed by the PTO since t = 0",
       [](S s) { return s.energy_absorbed; }},
      {"wave_elevation", "m",
       "incident wave elevation eta0 at the hull's current horizontal position (x, y of the body "
       "origin, moving with the hull; the undisturbed incident sea, no radiated or diffracted "
       "waves)",
       [](S s) { return s.wave_elevation; }},
      {"work_external", "J", "work done on the hull by the external load since t = 0",
       [](S s) { return s.work_external; }},
      {"work_hydro", "J",
       "work done on the hull by all hydrodynamic loads (added mass included) since t = 0",
       [](S s) { return s.work_hydro; }},
      {"work_damping", "J", "work of the damping and drag loads since t = 0 (negative)",
       [](S s) { return s.work_damping; }},
  };
  return c;
}

std::string column_header() {
  std::string h;
  for (const auto& c : sample_columns()) h += (h.empty() ? "" : ",") + std::string(c.name);
  return h;
}

}  // namespace bs
