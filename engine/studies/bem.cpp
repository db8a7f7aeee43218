// The hull's frequency-domain database from forced BIM runs; see bem.hpp.
#include "studies/bem.hpp"

#include <chrono>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "bim/forced.hpp"
#include "bim/maruo.hpp"
#include "bim/studies.hpp"
#include "core/error.hpp"
#include "hydro/clip.hpp"
#include "hydro/hydrostatics.hpp"

namespace bs::studies {
namespace {
using Clock = std::chrono::steady_clock;
using bim::window_mean;
using hydrodb::Cplx;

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
  // The body-exact Froude-Krylov part of the pressure force (hydrostatic + incident; x, y, yaw).
  std::array<std::vector<double>, 3> fk;
  // The far-field (Maruo) mean force of the run's linear wave field (bim/maruo.hpp); NaN when
  // the inner region leaves no annulus for it (`maruo_error` says why).
  Vec2 maruo = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  std::string maruo_error;
  Mat6 ainf = Mat6::Zero();
  int n = 0;
};

// Runs `motion` on `bim` for c.periods periods of w and collects `force(loads, motion)` in the
// last c.fit_periods.
// `far_field`: also record the free surface for the Maruo far field (the runs in waves; the
// radiation columns do not use it).
template <class Force>
Window forced_window(bim::WeakScatterer& bim, const bim::StudyConfig& c, double w, const Vec3& x0,
                     bim::Motion motion, Force force, bool far_field = true) {
  const double T = 2 * kPi / w;
  const int spp = bim::time_steps(bim, c, T);
  bim::ForcedRun run(bim, std::move(motion), T / spp);
  const int steps = c.periods * spp;
  const double t_fit = (c.periods - c.fit_periods) * T;
  Window win;
  bim::MaruoRecorder maruo(bim, w, x0.head<2>(), c.radius);
  for (int n = 0; n <= steps; ++n) {
    run.step();
    if (far_field && run.time() >= t_fit - 1e-9 * T) maruo.add(run.time(), run.state());
    if (run.loads_time() < t_fit - 1e-9 * T) continue;
    const bim::BimLoads& L = run.loads();
    const Vec6 f = force(L, run.motion_at_loads());
    win.t.push_back(run.loads_time());
    for (int i = 0; i < 6; ++i) win.f[i].push_back(f(i));
    const Vec6 quad = L.waterline_disturbance + L.velocity_squared;
    win.quad[0].push_back(quad(0));
    win.quad[1].push_back(quad(1));
    win.quad[2].push_back(quad(5));
    const Vec6 fk = L.hydrostatic + L.froude_krylov;
    win.fk[0].push_back(fk(0));
    win.fk[1].push_back(fk(1));
    win.fk[2].push_back(fk(5));
    win.far[0].push_back(L.far_field.x());
    win.far[1].push_back(L.far_field.y());
    win.ainf += L.added_mass;
    ++win.n;
  }
  if (win.n) win.ainf /= win.n;
  if (far_field) {
    try {
      win.maruo = maruo.result().force;
    } catch (const std::invalid_argument& e) {
      win.maruo_error = e.what();
    }
  }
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
    M.bottomRightCorner<3, 3>() +=
        I_cg + mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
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
  for (int i = 0; i < 2; ++i) {
    db.external_stiffness(i, i) = m.external.mooring_stiffness;
    db.external_damping(i, i) = m.external.mooring_damping;
  }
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

namespace {
// The mean drift parts of a window per H^2: near field (x, y, yaw: the applied force `f` plus
// the quadratic terms), its Froude-Krylov part, the momentum-flux probe (x, y; when it is on)
// and the Maruo far field (x, y; a warning and NaN when the inner region has no annulus for it).
struct DriftParts {
  Vec6 &near, &fk, &far, &maruo;
};
void mean_drift(const Window& win, double H, bool far_on, double w, DriftParts out) {
  const int dof[3] = {0, 1, 5};
  for (int q = 0; q < 3; ++q) {
    out.near(dof[q]) =
        (window_mean(win.t, win.f[dof[q]]) + window_mean(win.t, win.quad[q])) / (H * H);
    out.fk(dof[q]) = window_mean(win.t, win.fk[q]) / (H * H);
  }
  if (far_on)
    for (int q = 0; q < 2; ++q) out.far(q) = window_mean(win.t, win.far[q]) / (H * H);
  if (!win.maruo_error.empty()) {
    std::fprintf(stderr,
                 "bem: warning: no far-field (Maruo) drift at w = %.4g rad/s: %s; raise "
                 "hydro.bim.inner_radius\n",
                 w, win.maruo_error.c_str());
    out.maruo.head<2>().setConstant(std::numeric_limits<double>::quiet_NaN());  // not computed
    return;
  }
  out.maruo.head<2>() = win.maruo / (H * H);
}

Waves regular_waves(const Model& m, double w, double H, double beta, int ramp_periods) {
  WaveSpec ws;
  ws.frequency_hz = w / (2 * kPi);
  ws.amplitude = H;
  ws.direction_rad = beta;
  ws.ramp_periods = ramp_periods;
  ws.gravity = m.gravity;
  return Waves(ws);
}

// Everything one frequency needs: the model, the request, the grid and the rest pose.
struct FrequencyJob {
  const Model& m;
  const BemRequest& req;
  bim::StudyConfig c;
  bim::BimOptions o;
  Vec3 x0;
  double w;
};

// Column j of A(w) and B(w) from forced motion in calm water; returns the run's mean impulsive
// added mass.
Mat6 radiation_column(const FrequencyJob& job, int j, hydrodb::HydroDatabase& db, int iw) {
  const double w = job.w, a = j < 3 ? job.req.amplitude * job.c.radius : job.req.rotation;
  bim::WeakScatterer bim(job.o, Waves(), &job.m.hull.geometry->mesh);
  Window win = forced_window(
      bim, job.c, w, job.x0, mode_motion(job.x0, j, w, a, job.c.ramp_periods * 2 * kPi / w),
      [](const bim::BimLoads& L, const bim::ForcedState& s) {
        return Vec6(L.total() - L.hydrostatic - L.added_mass * s.accel);
      },
      false);
  for (int i = 0; i < 6; ++i) {
    const Vec2 ab = bim::fourier_fit(win.t, win.f[i], w);
    db.added_mass[iw](i, j) = ab(1) / (a * w * w);
    db.damping[iw](i, j) = -ab(0) / (a * w);
  }
  return win.ainf;
}

// X(w, beta), its Froude-Krylov part and the fixed-body drift from the hull held in waves.
void diffraction(const FrequencyJob& job, int ib, hydrodb::HydroDatabase& db, int iw) {
  const double w = job.w, H = job.req.wave_amplitude * job.c.radius;
  bim::WeakScatterer bim(job.o, regular_waves(job.m, w, H, db.beta[ib], job.c.ramp_periods),
                         &job.m.hull.geometry->mesh);
  const Vec3 x0 = job.x0;
  auto fixed = [x0](double t) {
    bim::ForcedState s;
    s.body.t = t;
    s.body.x = x0;
    return s;
  };
  std::array<std::vector<double>, 6> fk;
  Window win = forced_window(bim, job.c, w, x0, fixed,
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
  mean_drift(win, H, job.o.far_field_radius > 0, w,
             {db.drift_fixed_near[ib][iw], db.drift_fixed_fk[ib][iw], db.drift_fixed_far[ib][iw],
              db.drift_fixed_maruo[ib][iw]});
}

// SO(3)'s left Jacobian: the angular velocity of R = exp([th]x) is J(th) th'.
Mat3 left_jacobian(const Vec3& th) {
  const double a = th.norm();
  const Mat3 S = skew(th);
  if (a < 1e-8) return Mat3::Identity() + 0.5 * S;
  return Mat3::Identity() + (1 - std::cos(a)) / (a * a) * S +
         (a - std::sin(a)) / (a * a * a) * S * S;
}

// The free body's drift: the hull moving with its RAO (the wave's ramp on the motion too) in
// the waves of direction beta; the mean of the whole pressure force (with the impulsive term
// -A(t) x'') and the quadratic terms, and the far-field flux.
void free_body_drift(const FrequencyJob& job, int ib, hydrodb::HydroDatabase& db, int iw) {
  const double w = job.w, H = job.req.wave_amplitude * job.c.radius;
  const Waves waves = regular_waves(job.m, w, H, db.beta[ib], job.c.ramp_periods);
  const hydrodb::Vec6c xi = db.rao(iw, ib) * H;
  bim::WeakScatterer bim(job.o, waves, &job.m.hull.geometry->mesh);
  const Vec3 x0 = job.x0;
  auto amplitude = [xi, w, waves](double t, int order) {  // d^order/dt^order of Re{xi r e^{iwt}}
    const Cplx e(std::cos(w * t), std::sin(w * t)), iw(0, w);
    const double r = waves.ramp(t), rd = waves.ramp_dot(t), rdd = waves.ramp_ddot(t);
    const hydrodb::Vec6c z = order == 0 ? hydrodb::Vec6c(xi * r)
                             : order == 1
                                 ? hydrodb::Vec6c(xi * (rd + iw * r))
                                 : hydrodb::Vec6c(xi * (rdd + 2.0 * iw * rd + iw * iw * r));
    return Vec6((z * e).real());
  };
  auto motion = [=](double t) {
    bim::ForcedState s;
    s.body.t = t;
    const Vec6 q = amplitude(t, 0), qd = amplitude(t, 1), qdd = amplitude(t, 2);
    const Vec3 th = q.tail<3>();
    s.body.x = x0 + q.head<3>();
    s.body.V = qd.head<3>();
    const double a = th.norm();
    s.body.R = a > 0 ? Mat3(Eigen::AngleAxisd(a, th / a).toRotationMatrix()) : Mat3::Identity();
    const Mat3 J = left_jacobian(th);
    s.body.W = J * qd.tail<3>();
    const double h = 1e-5 / w;
    const Mat3 Jd = (left_jacobian(amplitude(t + h, 0).tail<3>()) -
                     left_jacobian(amplitude(t - h, 0).tail<3>())) /
                    (2 * h);
    s.accel << qdd.head<3>(), J * qdd.tail<3>() + Jd * qd.tail<3>();
    return s;
  };
  // The impulsive force as the coupled model has it (Kirchhoff's form in body axes):
  // -A nu_dot with nu_dot the body-axes rate of the body-axes velocities, turned to inertial
  // axes: (dV/dt - W x V, dW/dt). The coupling problems give -W x P only; with the inertial
  // dV/dt the mean force took an extra -A (W x V) (docs/physics.md "Hydrodynamic database").
  Window win = forced_window(bim, job.c, w, x0, motion,
                             [](const bim::BimLoads& L, const bim::ForcedState& s) {
                               Vec6 nu_dot = s.accel;
                               nu_dot.head<3>() -= s.body.W.cross(s.body.V);
                               return Vec6(L.total() - L.added_mass * nu_dot);
                             });
  mean_drift(win, H, job.o.far_field_radius > 0, w,
             {db.drift_free_near[ib][iw], db.drift_free_fk[ib][iw], db.drift_free_far[ib][iw],
              db.drift_free_maruo[ib][iw]});
  // Maruo: the mean force along the waves on a body that dissipates (or does nothing) is >= 0.
  const double along = std::cos(db.beta[ib]) * db.drift_free_near[ib][iw](0) +
                       std::sin(db.beta[ib]) * db.drift_free_near[ib][iw](1);
  if (along < 0)
    std::fprintf(stderr,
                 "bem: warning: the free body's near-field mean drift at w = %.4g rad/s is %.4g "
                 "N/m^2 against the waves, which Maruo's far-field relation forbids: the "
                 "pressure integral is not converged there (a lightly damped resonance?); compare "
                 "the far-field (Maruo) coefficient %.4g N/m^2\n",
                 w, along,
                 std::cos(db.beta[ib]) * db.drift_free_maruo[ib][iw](0) +
                     std::sin(db.beta[ib]) * db.drift_free_maruo[ib][iw](1));
}

// What an earlier database gives one frequency: nothing, the radiation columns, those and the
// hull held in waves (excitation, fixed-body drift), or everything (the free-body drift too).
enum Kept { kNothing = 0, kRadiation = 1, kDiffraction = 2, kEverything = 3 };

// Copies frequency iw's results from an earlier database of the same directions when it has
// that frequency, as far as it has them: a file without the Froude-Krylov parts of the drift
// (an older `bem`) gives only its radiation, one without the free-body part of the drift (or of
// an older bem, whose free-body impulsive force was wrong: docs/physics.md) no free-body drift;
// one without the Maruo far field (before it was computed) redoes the runs in waves.
Kept copy_previous(const hydrodb::HydroDatabase& p, hydrodb::HydroDatabase& db, int iw) {
  const double w = db.omega[iw];
  int k = -1;
  for (int q = 0; q < p.nw(); ++q)
    if (std::abs(p.omega[q] - w) <= 1e-9 * w) k = q;
  if (k < 0 || p.beta != db.beta || p.excitation_fk.empty()) return kNothing;
  db.added_mass[iw] = p.added_mass[k];
  db.damping[iw] = p.damping[k];
  if (p.drift_fixed_fk.empty() || p.drift_fixed_maruo.empty()) return kRadiation;
  for (int ib = 0; ib < db.nb(); ++ib) {
    db.excitation[ib][iw] = p.excitation[ib][k];
    db.excitation_fk[ib][iw] = p.excitation_fk[ib][k];
    db.drift_fixed_near[ib][iw] = p.drift_fixed_near[ib][k];
    db.drift_fixed_fk[ib][iw] = p.drift_fixed_fk[ib][k];
    if (!p.drift_fixed_far.empty()) db.drift_fixed_far[ib][iw] = p.drift_fixed_far[ib][k];
    db.drift_fixed_maruo[ib][iw] = p.drift_fixed_maruo[ib][k];
    if (p.drift_free_fk.empty() || p.drift_free_maruo.empty()) continue;
    db.drift_free_near[ib][iw] = p.drift_free_near[ib][k];
    db.drift_free_fk[ib][iw] = p.drift_free_fk[ib][k];
    if (!p.drift_free_far.empty()) db.drift_free_far[ib][iw] = p.drift_free_far[ib][k];
    db.drift_free_maruo[ib][iw] = p.drift_free_maruo[ib][k];
  }
  return p.drift_free_fk.empty() || p.drift_free_maruo.empty() ? kDiffraction : kEverything;
}

void report(const std::function<void(const BemProgress&)>& progress, BemProgress& pr,
            Clock::time_point t0, const std::string& what) {
  pr.done++;
  pr.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  pr.what = what;
  if (progress) progress(pr);
}

std::string label(double w, const std::string& rest) {
  char b[64];
  std::snprintf(b, sizeof b, "w %.4g rad/s ", w);
  return b + rest;
}
}  // namespace

hydrodb::HydroDatabase compute_database(const Model& m, const BemRequest& req,
                                        const std::function<void(const BemProgress&)>& progress) {
  if (req.omega.empty()) throw InputError("bem: no frequencies");
  if (std::isfinite(m.depth))
    throw InputError(m.source +
                     ": bem needs deep water (waves.depth = inf); the BIM has no "
                     "bottom boundary");
  hydrodb::HydroDatabase db;
  db.rho = m.rho;
  db.g = m.gravity;
  db.omega = req.omega;
  std::sort(db.omega.begin(), db.omega.end());
  db.beta = req.beta;
  db.axisymmetric = req.axisymmetric;
  fill_body_properties(m, db);
  const Vec3 x0 = rest_position(m);
  const int nw = db.nw(), nb = db.nb();
  db.added_mass.assign(nw, Mat6::Zero());
  db.damping.assign(nw, Mat6::Zero());
  db.excitation.assign(nb, std::vector<hydrodb::Vec6c>(nw, hydrodb::Vec6c::Zero()));
  db.excitation_fk = db.excitation;
  for (auto* d :
       {&db.drift_fixed_near, &db.drift_fixed_far, &db.drift_fixed_fk, &db.drift_fixed_maruo,
        &db.drift_free_near, &db.drift_free_far, &db.drift_free_fk, &db.drift_free_maruo})
    d->assign(nb, std::vector<Vec6>(nw, Vec6::Zero()));
  std::array<bool, 6> modes = req.modes;
  if (req.axisymmetric)
    modes = {modes[0] || modes[1], false, modes[2], false, modes[3] || modes[4], false};
  const int nmodes = static_cast<int>(std::count(modes.begin(), modes.end(), true));
  BemProgress pr;
  pr.total = nw * (nmodes + nb * (req.free_drift ? 2 : 1));
  Mat6 ainf_sum = Mat6::Zero();
  int ainf_n = 0;
  const bim::StudyConfig c = study_config(m, req, x0);  // the same at every frequency
  for (int iw = 0; iw < nw; ++iw) {
    const double w = db.omega[iw];
    const FrequencyJob job{m, req, c, bim::make_options(c, w), x0, w};
    Kept kept = kNothing;
    for (const auto* prev : req.previous)
      if (kept < kEverything) kept = std::max(kept, copy_previous(*prev, db, iw));
    for (int j = 0; j < 6 && kept < kRadiation; ++j) {
      if (!modes[j]) continue;
      const auto t0 = Clock::now();
      ainf_sum += radiation_column(job, j, db, iw);
      ++ainf_n;
      report(progress, pr, t0, label(w, hydrodb::kModeNames[j]));
    }
    if (req.axisymmetric && kept < kRadiation) {
      fill_by_axisymmetry(db.added_mass[iw]);
      fill_by_axisymmetry(db.damping[iw]);
    }
    if (kept >= kRadiation) pr.done += nmodes;
    for (int ib = 0; ib < nb; ++ib) {
      const std::string dir =
          "beta " + std::to_string(static_cast<int>(std::lround(db.beta[ib] / kDegToRad))) + " deg";
      auto t0 = Clock::now();
      if (kept < kDiffraction) {
        diffraction(job, ib, db, iw);
        report(progress, pr, t0, label(w, "diffraction " + dir));
      } else {
        pr.done++;
      }
      if (!req.free_drift) continue;
      if (kept == kEverything) {
        pr.done++;
        continue;
      }
      t0 = Clock::now();
      free_body_drift(job, ib, db, iw);
      report(progress, pr, t0, label(w, "free body in waves " + dir));
    }
  }
  if (ainf_n > 0) db.added_mass_inf = ainf_sum / ainf_n;
  if (ainf_n == 0 && !req.previous.empty()) {
    // Every frequency came from earlier databases: their A(inf), weighted by their frequencies.
    Mat6 sum = Mat6::Zero();
    int n = 0;
    for (const auto* prev : req.previous) {
      sum += prev->nw() * prev->added_mass_inf;
      n += prev->nw();
    }
    if (n > 0) db.added_mass_inf = sum / n;
  }
  if (req.axisymmetric) fill_by_axisymmetry(db.added_mass_inf);
  if (!req.free_drift)
    db.drift_free_near.clear(), db.drift_free_far.clear(), db.drift_free_fk.clear(),
        db.drift_free_maruo.clear();
  const double dt = req.irf_dt > 0 ? req.irf_dt : kPi / (8 * db.omega.back());
  const double t_end = req.irf_t_end > 0 ? req.irf_t_end : 20 * 2 * kPi / db.omega.front();
  hydrodb::impulse_response(db, dt, t_end);
  return db;
}

}  // namespace bs::studies
