// Forced radiation and fixed-body diffraction runs of the hemisphere; see studies.hpp.
#include "bim/studies.hpp"

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <stdexcept>

#include "bim/forced.hpp"
#include "bim/maruo.hpp"
#include "core/error.hpp"
#include "geometry/hull.hpp"

namespace bs::bim {

void apply_params(const Scenario& p, StudyConfig& c) {
  c.radial = static_cast<int>(p.integer("hull.radial_sections"));
  c.vertical = static_cast<int>(p.integer("hull.vertical_sections"));
  c.nodes_per_wavelength = static_cast<int>(p.integer("hydro.bim.nodes_per_wavelength"));
  c.inner_radius = p.real("hydro.bim.inner_radius");
  c.beach_width = p.real("hydro.bim.beach_width");
  c.beach_stretch = p.real("hydro.bim.beach_stretch");
  c.beach_damping = p.real("hydro.bim.beach_damping");
  c.polar = p.text("hydro.bim.grid") == "polar";
  c.near_spacing = p.real("hydro.bim.near_spacing") * c.radius;
  c.near_stretch = p.real("hydro.bim.near_stretch");
  c.first_ring = p.real("hydro.bim.first_ring");
  c.ld = p.real("hydro.bim.desing_ld");
  c.alpha = p.real("hydro.bim.desing_alpha");
  c.ld_ref = p.real("hydro.bim.desing_ref");
  c.waterplane_margin = p.real("hydro.bim.waterplane_margin");
  c.far_field_factor = p.real("hydro.bim.far_field_factor");
  if (c.polar && !(c.first_ring > c.waterplane_margin))
    throw InputError(
        "hydro.bim.first_ring = " + std::to_string(c.first_ring) +
        " must be above hydro.bim.waterplane_margin = " + std::to_string(c.waterplane_margin) +
        ": the first ring of free-surface nodes would be masked with the waterplane");
  c.far_field_radius = p.real("hydro.bim.far_field_radius") * c.radius;
  c.reuse = p.text("hydro.bim.solver") == "reuse";
  c.mixed = p.text("hydro.bim.solver") == "mixed";
  c.tol = p.real("hydro.bim.solver_tolerance");
  c.max_iterations = static_cast<int>(p.integer("hydro.bim.solver_max_iterations"));
  c.memory_rate_following = p.text("hydro.bim.memory_rate") == "following";
  c.memory_rate_reciprocal = p.text("hydro.bim.memory_rate") == "reciprocal";
  c.impulsive_convective = p.text("hydro.bim.impulsive_velocity") == "convective";
}

BimOptions make_options(const StudyConfig& c, double omega) {
  BimOptions o;
  o.rho = c.rho;
  o.g = c.g;
  const double lambda = 2 * kPi * c.g / (omega * omega);
  GridSpec& gs = o.grid;
  gs.spacing = lambda / c.nodes_per_wavelength;
  gs.kind = c.polar ? GridKind::Polar : GridKind::Cartesian;
  gs.near_spacing = c.near_spacing;
  const double h0 = c.near_spacing > 0 && c.near_spacing < gs.spacing ? c.near_spacing : gs.spacing;
  gs.hole_radius = c.hole_radius >= 0 ? c.hole_radius : c.radius + c.first_ring * h0;
  gs.near_stretch = c.near_stretch;
  gs.inner_half = std::max(c.inner_radius * lambda, c.radius + 4 * gs.spacing);
  if (c.far_field_radius > 0) {
    // The control circle must lie in the undamped inner region, a node spacing inside its edge
    // (the beach's damping starts there and absorbs the momentum flux the probe measures).
    const double r_max = gs.inner_half - gs.spacing;
    if (c.far_field_radius > r_max) {
      const double R = c.radius > 0 ? c.radius : 1.0;
      char msg[512];
      std::snprintf(msg, sizeof msg,
                    "hydro.bim.far_field_radius = %.4g hull radii (%.4g m) puts the far-field "
                    "control circle outside the inner region of the free-surface grid at "
                    "omega %.4g rad/s (undamped out to %.4g m, then the numerical beach): the "
                    "largest valid radius is %.4g hull radii (%.4g m); lower it or raise "
                    "hydro.bim.inner_radius",
                    c.far_field_radius / R, c.far_field_radius, omega, gs.inner_half, r_max / R,
                    r_max);
      throw InputError(msg);
    }
  }
  gs.beach_width = c.beach_width * lambda;
  gs.stretch = c.beach_stretch;
  gs.damping_peak = c.beach_damping * omega;
  gs.ld = c.ld;
  gs.alpha = c.alpha;
  gs.ref = c.ld_ref;
  o.far_factor = c.far_field_factor;
  o.waterplane_margin = c.waterplane_margin;
  o.reuse = c.reuse;
  o.mixed = c.mixed;
  o.tol = c.tol;
  o.max_iterations = c.max_iterations;
  o.drag = false;
  o.k_ref = omega * omega / c.g;
  o.far_field_radius = c.far_field_radius;
  o.memory_rate_following = c.memory_rate_following;
  o.memory_rate_reciprocal = c.memory_rate_reciprocal;
  o.impulsive_convective = c.impulsive_convective;
  return o;
}

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

int time_steps(const WeakScatterer& bim, const StudyConfig& c, double T) {
  const double dmax = bim.max_time_step();
  int spp = c.steps_per_period;
  if (c.auto_steps) spp = std::max(spp, static_cast<int>(std::ceil(T / dmax)));
  const double dt = T / spp;
  if (dt > dmax)
    throw InputError("BIM: time step " + std::to_string(dt) + " s is above the stability limit " +
                     std::to_string(dmax) + " s of the free-surface grid (smallest spacing " +
                     std::to_string(bim.grid().min_spacing()) + " m); use --steps-per-period >= " +
                     std::to_string(static_cast<int>(std::ceil(T / dmax))) +
                     " or a coarser hydro.bim.near_spacing");
  return spp;
}

namespace {
geom::PanelMesh hull_of(const StudyConfig& c) {
  return geom::hemisphere_panels(c.radius, c.freeboard, c.radial, c.vertical, true);
}

// Step `done` of `total` finished: the progress callback at every 1 % and at the end.
void report(const StudyProgress& progress, int done, int total) {
  if (!progress) return;
  const long d = done, t = std::max(total, 1);
  if (done >= total || 100 * d / t != 100 * (d - 1) / t) progress(done, total);
}
}  // namespace

RadiationResult run_radiation(const StudyConfig& c, const std::string& mode, double ka,
                              double amplitude) {
  int dof;
  if (mode == "surge")
    dof = 0;
  else if (mode == "heave")
    dof = 2;
  else if (mode == "pitch")
    dof = 4;
  else
    throw std::runtime_error("radiation: unknown mode " + mode);
  const auto t_start = Clock::now();
  const double omega = std::sqrt(ka * c.g / c.radius), T = 2 * kPi / omega;
  BimOptions o = make_options(c, omega);
  geom::PanelMesh hull = hull_of(c);
  WeakScatterer bim(o, Waves(), &hull);
  const double Tr = c.ramp_periods * T;
  auto motion = [&](double t) {
    ForcedState m;
    m.body.t = t;
    double rd, rdd;
    const double r = start_ramp(t, Tr, &rd, &rdd);
    const double s = std::sin(omega * t), co = std::cos(omega * t);
    const double q = amplitude * r * s;
    const double qd = amplitude * (rd * s + r * omega * co);
    const double qdd = amplitude * (rdd * s + 2 * rd * omega * co - r * omega * omega * s);
    if (dof < 3) {
      m.body.x(dof) = q;
      m.body.V(dof) = qd;
      m.accel(dof) = qdd;
    } else {
      m.body.R = Eigen::AngleAxisd(q, Vec3::UnitY()).toRotationMatrix();
      m.body.W.y() = qd;
      m.accel(4) = qdd;
    }
    return m;
  };
  const int spp = time_steps(bim, c, T);
  const double dt = T / spp;
  ForcedRun run(bim, motion, dt);
  const int steps = c.periods * spp;
  const double t_fit = (c.periods - c.fit_periods) * T;
  std::vector<double> ts, fs, fx, wl, v2, ff;
  double ainf_sum = 0;
  int ainf_n = 0;
  RadiationResult res;
  res.steps_per_period = spp;
  MaruoRecorder maruo(bim, omega, Vec2::Zero(), c.radius);
  for (int n = 0; n <= steps; ++n) {
    run.step();
    if (run.time() >= t_fit - 1e-9 * T) maruo.add(run.time(), run.state());
    const double t = run.loads_time();
    if (t >= t_fit - 1e-9 * T) {
      const BimLoads& L = run.loads();
      const ForcedState& m = run.motion_at_loads();
      const Vec6 f = L.total() - L.hydrostatic - L.added_mass * m.accel;
      ts.push_back(t);
      fs.push_back(f(dof));
      fx.push_back((L.total() - L.added_mass * m.accel)(0));
      wl.push_back(L.waterline_disturbance(0));
      v2.push_back(L.velocity_squared(0));
      ff.push_back(L.far_field.x());
      ainf_sum += L.added_mass(dof, dof);
      ++ainf_n;
    }
    if (n == 0) {
      res.unknowns = bim.unknowns();
      res.body_panels = bim.wet().count();
      res.fs_nodes = bim.active_nodes();
    }
    report(c.progress, n + 1, steps + 1);
  }
  const Vec2 ab = fourier_fit(ts, fs, omega);
  res.mean_force = window_mean(ts, fx);
  res.mean_waterline = window_mean(ts, wl);
  res.mean_velocity_squared = window_mean(ts, v2);
  res.mean_far_field = window_mean(ts, ff);
  try {
    const MaruoDrift md = maruo.result();
    res.mean_maruo = md.force.x();
    res.radiated_power = md.radiated_power;
  } catch (const std::invalid_argument&) {
  }
  // F = A q w^2 sin - B q w cos.
  res.ka = ka;
  res.omega = omega;
  res.A = ab(1) / (amplitude * omega * omega);
  res.B = -ab(0) / (amplitude * omega);
  const double a = c.radius;
  const double norm = c.rho * 2.0 / 3.0 * kPi * a * a * a * (dof >= 3 ? a * a : 1.0);
  res.added_mass = res.A / norm;
  res.damping = res.B / (norm * omega);
  res.added_mass_inf = ainf_n ? ainf_sum / ainf_n / norm : 0.0;
  res.timings = bim.timings();
  res.solver = bim.solver().stats();
  res.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return res;
}

DiffractionResult run_diffraction(const StudyConfig& c, double ka, double H) {
  const auto t_start = Clock::now();
  const double omega = std::sqrt(ka * c.g / c.radius), T = 2 * kPi / omega;
  BimOptions o = make_options(c, omega);
  WaveSpec ws;
  ws.frequency_hz = omega / (2 * kPi);
  ws.amplitude = H;
  ws.ramp_periods = c.ramp_periods;
  ws.gravity = c.g;
  Waves waves(ws);
  geom::PanelMesh hull = hull_of(c);
  WeakScatterer bim(o, waves, &hull);
  auto motion = [](double t) {
    ForcedState m;
    m.body.t = t;
    return m;
  };
  const int spp = time_steps(bim, c, T);
  const double dt = T / spp;
  ForcedRun run(bim, motion, dt);
  const int steps = c.periods * spp;
  const double t_fit = (c.periods - c.fit_periods) * T;
  std::vector<double> ts, f1, f3, k1, k3, wl, v2, ff;
  DiffractionResult res;
  res.steps_per_period = spp;
  MaruoRecorder maruo(bim, omega, Vec2::Zero(), c.radius);
  for (int n = 0; n <= steps; ++n) {
    run.step();
    if (run.time() >= t_fit - 1e-9 * T) maruo.add(run.time(), run.state());
    const double t = run.loads_time();
    if (n == 0) res.unknowns = bim.unknowns();
    report(c.progress, n + 1, steps + 1);
    if (t < t_fit - 1e-9 * T) continue;
    const BimLoads& L = run.loads();
    const Vec6 fk = L.hydrostatic + L.froude_krylov;
    const Vec6 f = fk + L.memory + L.impulsive_incident + L.coupling;
    ts.push_back(t);
    f1.push_back(f(0));
    f3.push_back(f(2));
    k1.push_back(fk(0));
    k3.push_back(fk(2));
    wl.push_back(L.waterline_disturbance(0));
    v2.push_back(L.velocity_squared(0));
    ff.push_back(L.far_field.x());
  }
  res.mean_force = window_mean(ts, f1);
  res.mean_waterline = window_mean(ts, wl);
  res.mean_velocity_squared = window_mean(ts, v2);
  res.mean_far_field = window_mean(ts, ff);
  try {
    const MaruoDrift md = maruo.result();
    res.mean_maruo = md.force.x();
    res.radiated_power = md.radiated_power;
    res.interference_power = md.interference_power;
  } catch (const std::invalid_argument&) {
  }
  auto amp_phase = [&](const std::vector<double>& f, double& amp, double& ph) {
    const Vec2 ab = fourier_fit(ts, f, omega);
    amp = std::hypot(ab(0), ab(1)) / H;
    ph = std::atan2(ab(1), ab(0)) / kDegToRad;
  };
  double dummy;
  res.ka = ka;
  res.omega = omega;
  amp_phase(f3, res.heave_amp, res.heave_phase_deg);
  amp_phase(f1, res.surge_amp, res.surge_phase_deg);
  amp_phase(k3, res.heave_fk_amp, dummy);
  amp_phase(k1, res.surge_fk_amp, dummy);
  res.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return res;
}

void run_hump(HumpSamples& out, const GridSpec& gs, double A, double s, double dt, double t_end,
              const std::vector<double>& radii, const StudyProgress& progress) {
  if (!(A > 0) || !(s > 0) || !(dt > 0) || !(t_end >= 0))
    throw InputError("hump: need amplitude, width and time step > 0 and a duration >= 0");
  BimOptions o;
  o.grid = gs;
  WeakScatterer bim(o, Waves(), nullptr);
  auto motion = [](double t) {
    ForcedState m;
    m.body.t = t;
    return m;
  };
  ForcedRun run(bim, motion, dt);
  const FreeSurfaceGrid& g = bim.grid();
  for (int k = 0; k < g.size(); ++k)
    run.state()(k) = A * std::exp(-g.offset(k).squaredNorm() / (s * s));
  out = HumpSamples();
  std::vector<int> probe;
  for (double r : radii) {
    int best = 0;
    for (int k = 0; k < g.size(); ++k)
      if ((g.offset(k) - Vec2(r, 0)).norm() < (g.offset(best) - Vec2(r, 0)).norm()) best = k;
    probe.push_back(best);
    out.radius.push_back(g.offset(best).norm());
  }
  out.eta.assign(probe.size(), {});
  out.steps = static_cast<int>(std::round(t_end / dt));
  auto record = [&] {
    for (size_t p = 0; p < probe.size(); ++p) out.eta[p].push_back(run.state()(probe[p]));
    out.t.push_back(run.time());
  };
  record();
  for (int n = 1; n <= out.steps; ++n) {
    run.step();
    record();
    report(progress, n, out.steps);
  }
  if (out.steps == 0 && progress) progress(0, 0);  // nothing to step: done == total
}

HumpSamples run_hump(const GridSpec& gs, double A, double s, double dt, double t_end,
                     const std::vector<double>& radii, const StudyProgress& progress) {
  HumpSamples out;
  run_hump(out, gs, A, s, dt, t_end, radii, progress);
  return out;
}

BeachRings run_beach(const StudyConfig& c, double ka, double amplitude) {
  if (!(ka > 0) || !(amplitude > 0) || c.periods < 3)
    throw InputError("beach: need ka > 0, amplitude > 0 and >= 3 periods");
  const auto t0 = Clock::now();
  BeachRings out;
  out.ka = ka;
  out.amplitude = amplitude;
  out.omega = std::sqrt(ka * c.g / c.radius);
  out.k = ka / c.radius;
  const double omega = out.omega, T = 2 * kPi / omega;
  BimOptions o = make_options(c, omega);
  geom::PanelMesh hull = hull_of(c);
  WeakScatterer bim(o, Waves(), &hull);
  auto motion = [&](double t) {
    ForcedState m;
    m.body.t = t;
    double rd, rdd;
    const double r = start_ramp(t, 2 * T, &rd, &rdd);
    m.body.x.z() = amplitude * r * std::sin(omega * t);
    m.body.V.z() = amplitude * (rd * std::sin(omega * t) + r * omega * std::cos(omega * t));
    return m;
  };
  const int steps_per_period = time_steps(bim, c, T), periods = c.periods;
  out.steps_per_period = steps_per_period;
  ForcedRun run(bim, motion, T / steps_per_period);
  const FreeSurfaceGrid& g = bim.grid();
  std::vector<int> rings;
  for (int i = 0; i < g.nx(); ++i) {
    const double r = g.offset(g.index(i, 0)).norm();
    if (r >= 2.0 * c.radius && r <= g.spec().inner_half) {
      rings.push_back(i);
      out.radius.push_back(r);
    }
  }
  if (rings.empty()) throw InputError("beach: no ring of the inner region beyond 2 R");
  out.ring_amplitude.assign(rings.size(), 0.0);
  for (int n = 0; n < periods * steps_per_period; ++n) {
    run.step();
    if (n >= (periods - 1) * steps_per_period) {
      const std::complex<double> e = std::polar(1.0, omega * run.time());  // on e^{-i w t}
      for (size_t q = 0; q < rings.size(); ++q) {
        double mean = 0;
        for (int j = 0; j < g.ny(); ++j) mean += run.state()(g.index(rings[q], j));
        out.ring_amplitude[q] += mean / g.ny() * e * (2.0 / steps_per_period);
      }
    }
    report(c.progress, n + 1, periods * steps_per_period);
  }
  out.unknowns = bim.unknowns();
  out.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace bs::bim
