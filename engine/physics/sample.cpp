// One interpolation of recorded samples (see simulation.hpp): the window ends of every summary.
#include <algorithm>

#include "physics/simulation.hpp"

namespace bs {

Sample interpolate_sample(const Sample& a, const Sample& b, double t) {
  if (!(b.t > a.t)) return b;
  const double u = (t - a.t) / (b.t - a.t);
  auto mix = [u](const auto& x, const auto& y) { return (1 - u) * x + u * y; };
  Sample r = a;
  r.t = t;
  r.position = mix(a.position, b.position);
  r.q = a.q.slerp(u, b.q);
  r.euler = mix(a.euler, b.euler);
  r.v = mix(a.v, b.v);
  r.w = mix(a.w, b.w);
  r.eta7 = mix(a.eta7, b.eta7);
  r.eta7_dot = mix(a.eta7_dot, b.eta7_dot);
  r.pto_torque = mix(a.pto_torque, b.pto_torque);
  r.pto_power = mix(a.pto_power, b.pto_power);
  r.energy_absorbed = mix(a.energy_absorbed, b.energy_absorbed);
  r.work_external = mix(a.work_external, b.work_external);
  r.work_hydro = mix(a.work_hydro, b.work_hydro);
  r.work_damping = mix(a.work_damping, b.work_damping);
  r.mechanical_energy = mix(a.mechanical_energy, b.mechanical_energy);
  r.wave_elevation = mix(a.wave_elevation, b.wave_elevation);
  for (size_t i = 0; i < r.markers.size() && i < b.markers.size(); ++i)
    r.markers[i] = mix(a.markers[i], b.markers[i]);
  for (size_t i = 0; i < r.impulse.size() && i < b.impulse.size(); ++i)
    r.impulse[i] = mix(a.impulse[i], b.impulse[i]);
  r.momentum = mix(a.momentum, b.momentum);
  return r;
}

Sample interpolate_samples(const std::vector<Sample>& s, double t) {
  if (s.empty()) return Sample{};
  if (t <= s.front().t) return s.front();
  if (t >= s.back().t) return s.back();
  auto it =
      std::lower_bound(s.begin(), s.end(), t, [](const Sample& a, double x) { return a.t < x; });
  if (it->t == t) return *it;
  return interpolate_sample(*(it - 1), *it, t);
}

}  // namespace bs
