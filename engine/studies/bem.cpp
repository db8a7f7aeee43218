// The hull's frequency-domain database from forced BIM runs; see bem.hpp.
#include "studies/bem.hpp"

#include <chrono>
#include <cstdio>

#include "bim/forced.hpp"
#include "bim/studies.hpp"
#include "core/error.hpp"
#include "hydro/clip.hpp"
#include "hydro/hydrostatics.hpp"

namespace bs::studies {
namespace {
using Clock = std::chrono::steady_clock;
using hydrodb::Cplx;

// Trapezoidal mean of f over the samples.
double window_mean(const std::vector<double>& t, const std::vector<double>& f) {
  double s = 0;
  for (size_t i = 0; i + 1 < f.size(); ++i) s += 0.5 * (f[i] + f[i + 1]) * (t[i + 1] - t[i]);
  return t.size() > 1 ? s / (t.back() - t.front()) : 0.0;
}

Mat3 skew(const Vec3& r) {
  Mat3 S;
  S << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return S;
}

// The BIM discretization of the model's hull at forcing frequency w (as the coupled model).
bim::StudyConfig study_config(const Model& m, const BemRequest& req, const Vec3& x0) {
  bim::StudyConfig c;
  c.radius = 0;
  for (const Vec3& v : m.hull.geometry->mesh.vertices)
    if (v.z() + x0.z() <= 1e-9) c.radius = std::max(c.radius, v.head<2>().norm());
  if (!(c.radius > 0)) c.radius = m.hull.radius;
  c.rho = m.rho;
  c.g = m.gravity;
  try {
    bim::apply_params(m.params, c);
  } catch (const InputError& e) {
    throw InputError(m.source + ": " + e.what());
  }
  c.periods = req.periods;
  c.fit_periods = req.fit_periods;
  c.ramp_periods = req.ramp_periods;
  c.steps_per_period = req.steps_per_period;
  return c;
}

// Samples of one forced run over its fit window: the time, the six components of a force and
// the impulsive added mass.
struct Window {
  std::vector<double> t;
  std::array<std::vector<double>, 6> f;
  // The quadratic terms the applied pressure leaves out (x, y, yaw) and the far-field momentum
  // flux (x, y): parts of the mean drift force.
  std::array<std::vector<double>, 3> quad;
  std::array<std::vector<double>, 2> far;
  Mat6 ainf = Mat6::Zero();
  int n = 0;
};

// Runs `motion` on `bim` for c.periods periods of w and collects `force(loads, motion)` in the
// last c.fit_periods.
template <class Force>
Window forced_window(bim::WeakScatterer& bim, const bim::StudyConfig& c, double w,
                     bim::Motion motion, Force force) {
  const double T = 2 * kPi / w;
  const int spp = bim::time_steps(bim, c, T);
  bim::ForcedRun run(bim, std::move(motion), T / spp);
  const int steps = c.periods * spp;
  const double t_fit = (c.periods - c.fit_periods) * T;
  Window win;
  for (int n = 0; n <= steps; ++n) {
    run.step();
    if (run.loads_time() < t_fit - 1e-9 * T) continue;
    const bim::BimLoads& L = run.loads();
    const Vec6 f = force(L, run.motion_at_loads());
    win.t.push_back(run.loads_time());
    for (int i = 0; i < 6; ++i) win.f[i].push_back(f(i));
    const Vec6 quad = L.waterline_disturbance + L.velocity_squared;
    win.quad[0].push_back(quad(0));
    win.quad[1].push_back(quad(1));
    win.quad[2].push_back(quad(5));
    win.far[0].push_back(L.far_field.x());
    win.far[1].push_back(L.far_field.y());
    win.ainf += L.added_mass;
    ++win.n;
  }
  if (win.n) win.ainf /= win.n;
  return win;
}

// Sway and roll columns from surge and pitch for a hull of revolution (see BemRequest).
void fill_by_axisymmetry(Mat6& A) {
  // Heave-surge and heave-pitch couplings vanish by the symmetry x -> -x, yaw by the rotation.
  const double a11 = A(0, 0), a15 = A(0, 4), a51 = A(4, 0), a55 = A(4, 4), a33 = A(2, 2);
  A.setZero();
  A(0, 0) = A(1, 1) = a11;
  A(2, 2) = a33;
  A(3, 3) = A(4, 4) = a55;
  A(0, 4) = a15;
  A(4, 0) = a51;
  A(1, 3) = -a15;
  A(3, 1) = -a51;
}

bim::Motion mode_motion(const Vec3& x0, int j, double w, double amp, double ramp_T) {
  return [=](double t) {
    bim::ForcedState s;
    s.body.t = t;
    s.body.x = x0;
    double rd, rdd;
    const double r = bim::start_ramp(t, ramp_T, &rd, &rdd);
    const double sn = std::sin(w * t), co = std::cos(w * t);
    const double q = amp * r * sn, qd = amp * (rd * sn + r * w * co);
    const double qdd = amp * (rdd * sn + 2 * rd * w * co - r * w * w * sn);
    if (j < 3) {
      s.body.x(j) += q;
      s.body.V(j) = qd;
    } else {
      s.body.R = Eigen::AngleAxisd(q, Vec3::Unit(j - 3)).toRotationMatrix();
      s.body.W(j - 3) = qd;
    }
    s.accel(j) = qdd;
    return s;
  };
}
}  // namespace

Vec3 rest_position(const Model& m) {
  const hydro::Equilibrium e = hydro::equilibrium_heave(m.hull.geometry->mesh, Mat3::Identity(),
                                                        Vec3::Zero(), m.rho, m.total_mass());
  return Vec3(0, 0, e.heave);
}

void fill_body_properties(const Model& m, hydrodb::HydroDatabase& db) {
  const Vec3 x0 = rest_position(m);
  // Mass matrix about the origin: the hull and the pendulum bob locked at its initial angle.
  Mat6 M = Mat6::Zero();
  auto add_body = [&](double mass, const Vec3& r, const Mat3& I_cg) {
    M.topLeftCorner<3, 3>() += mass * Mat3::Identity();
    M.topRightCorner<3, 3>() += -mass * skew(r);
    M.bottomLeftCorner<3, 3>() += mass * skew(r);
    M.bottomRightCorner<3, 3>() += I_cg + mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  };
  add_body(m.hull.mass, m.hull.cg, m.hull.inertia_cg);
  Vec3 cg = m.hull.mass * m.hull.cg;
  if (m.pendulum.enabled) {
    const Vec3 rp = m.pendulum.position(m.pendulum.initial_angle);
    add_body(m.pendulum.mass, rp, Mat3::Zero());
    cg += m.pendulum.mass * rp;
  }
  cg /= m.total_mass();
  db.mass = M;
  db.cg = cg;
  std::vector<Vec3> pts;
  hydro::transform_points(m.hull.geometry->mesh.vertices, Mat3::Identity(), x0, pts);
  hydro::WetSurface wet;
  hydro::clip_mesh(pts, m.hull.geometry->mesh.faces, hydro::PlaneLevel(), wet);
  const hydro::Hydrostatics h =
      hydro::calm_water_hydrostatics(wet, x0, m.rho, m.gravity, m.total_mass(), x0 + cg);
  db.stiffness = h.stiffness;
  db.volume = h.volume;
  db.cb = h.buoyancy_centre - x0;
}

hydrodb::HydroDatabase compute_database(const Model& m, const BemRequest& req,
                                        const std::function<void(const BemProgress&)>& progress) {
  if (req.omega.empty()) throw InputError("bem: no frequencies");
  if (std::isfinite(m.depth))
    throw InputError(m.source + ": bem needs deep water (waves.depth = inf); the BIM has no "
                                "bottom boundary");
  hydrodb::HydroDatabase db;
  db.rho = m.rho;
  db.g = m.gravity;
  db.omega = req.omega;
  std::sort(db.omega.begin(), db.omega.end());
  db.beta = req.beta;
  fill_body_properties(m, db);
  const Vec3 x0 = rest_position(m);
  const int nw = db.nw(), nb = db.nb();
  db.added_mass.assign(nw, Mat6::Zero());
  db.damping.assign(nw, Mat6::Zero());
  db.excitation.assign(nb, std::vector<hydrodb::Vec6c>(nw, hydrodb::Vec6c::Zero()));
  db.excitation_fk = db.excitation;
  db.drift_fixed_near.assign(nb, std::vector<Vec6>(nw, Vec6::Zero()));
  db.drift_fixed_far.assign(nb, std::vector<Vec6>(nw, Vec6::Zero()));
  BemProgress pr;
  std::array<bool, 6> modes = req.modes;
  if (req.axisymmetric) modes = {modes[0] || modes[1], false, modes[2], false, modes[3] || modes[4], false};
  pr.total = nw * (static_cast<int>(std::count(modes.begin(), modes.end(), true)) + nb);
  const geom::PanelMesh& hull = m.hull.geometry->mesh;
  Mat6 ainf_sum = Mat6::Zero();
  int ainf_n = 0;
  for (int iw = 0; iw < nw; ++iw) {
    const double w = db.omega[iw], T = 2 * kPi / w;
    const bim::StudyConfig c = study_config(m, req, x0);
    const bim::BimOptions o = bim::make_options(c, w);
    for (int j = 0; j < 6; ++j) {
      if (!modes[j]) continue;
      const auto t0 = Clock::now();
      const double a = j < 3 ? req.amplitude * c.radius : req.rotation;
      bim::WeakScatterer bim(o, Waves(), &hull);
      Window win = forced_window(bim, c, w, mode_motion(x0, j, w, a, c.ramp_periods * T),
                                 [](const bim::BimLoads& L, const bim::ForcedState& s) {
                                   return Vec6(L.total() - L.hydrostatic - L.added_mass * s.accel);
                                 });
      for (int i = 0; i < 6; ++i) {
        const Vec2 ab = bim::fourier_fit(win.t, win.f[i], w);
        db.added_mass[iw](i, j) = ab(1) / (a * w * w);
        db.damping[iw](i, j) = -ab(0) / (a * w);
      }
      ainf_sum += win.ainf;
      ++ainf_n;
      pr.done++;
      pr.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
      char what[96];
      std::snprintf(what, sizeof what, "w %.4g rad/s %s", w, hydrodb::kModeNames[j]);
      pr.what = what;
      if (progress) progress(pr);
    }
    for (int ib = 0; ib < nb; ++ib) {
      const auto t0 = Clock::now();
      const double H = req.wave_amplitude * c.radius;
      WaveSpec ws;
      ws.frequency_hz = w / (2 * kPi);
      ws.amplitude = H;
      ws.direction_rad = db.beta[ib];
      ws.ramp_periods = c.ramp_periods;
      ws.gravity = m.gravity;
      bim::WeakScatterer bim(o, Waves(ws), &hull);
      auto fixed = [x0](double t) {
        bim::ForcedState s;
        s.body.t = t;
        s.body.x = x0;
        return s;
      };
      std::array<std::vector<double>, 6> fk;
      Window win = forced_window(bim, c, w, fixed,
                                 [&fk](const bim::BimLoads& L, const bim::ForcedState&) {
                                   const Vec6 f = L.hydrostatic + L.froude_krylov;
                                   for (int i = 0; i < 6; ++i) fk[i].push_back(f(i));
                                   return Vec6(f + L.memory + L.impulsive_incident + L.coupling);
                                 });
      const size_t skip = fk[0].size() - win.t.size();  // samples before the fit window
      for (int i = 0; i < 6; ++i) {
        const Vec2 ab = bim::fourier_fit(win.t, win.f[i], w);
        db.excitation[ib][iw](i) = Cplx(ab(0), -ab(1)) / H;  // F = Re{X H e^{i w t}}
        const std::vector<double> fki(fk[i].begin() + skip, fk[i].end());
        const Vec2 kb = bim::fourier_fit(win.t, fki, w);
        db.excitation_fk[ib][iw](i) = Cplx(kb(0), -kb(1)) / H;
      }
      Vec6& near = db.drift_fixed_near[ib][iw];
      Vec6& far = db.drift_fixed_far[ib][iw];
      const int dof[3] = {0, 1, 5};
      for (int q = 0; q < 3; ++q)
        near(dof[q]) =
            (window_mean(win.t, win.f[dof[q]]) + window_mean(win.t, win.quad[q])) / (H * H);
      if (o.far_field_radius > 0)
        for (int q = 0; q < 2; ++q) far(q) = window_mean(win.t, win.far[q]) / (H * H);
      pr.done++;
      pr.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
      char what[96];
      std::snprintf(what, sizeof what, "w %.4g rad/s diffraction beta %.4g deg", w,
                    db.beta[ib] / kDegToRad);
      pr.what = what;
      if (progress) progress(pr);
    }
  }
  if (ainf_n) db.added_mass_inf = ainf_sum / ainf_n;
  if (req.axisymmetric) {
    for (Mat6& A : db.added_mass) fill_by_axisymmetry(A);
    for (Mat6& B : db.damping) fill_by_axisymmetry(B);
    fill_by_axisymmetry(db.added_mass_inf);
  }
  const double dt = req.irf_dt > 0 ? req.irf_dt : kPi / (8 * db.omega.back());
  const double t_end = req.irf_t_end > 0 ? req.irf_t_end : 20 * 2 * kPi / db.omega.front();
  hydrodb::impulse_response(db, dt, t_end);
  return db;
}

}  // namespace bs::studies
