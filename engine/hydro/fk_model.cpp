// The "froude-krylov" hydro model; see fk_model.hpp.
#include "hydro/fk_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "hydro/cummins_model.hpp"
#include "hydro/low_pass.hpp"
#include "hydro/options.hpp"
#include "hydrodb/capytaine_nc.hpp"
#include "scene/snapshot.hpp"

namespace bs::hydro {

FkOptions FkOptions::from(const Model& m) {
  const Scenario& p = m.params;
  FkOptions o;
  o.rho = m.rho;
  o.g = m.gravity;
  o.pressure = pressure_options(m);
  o.drag = drag_options(m);
  const auto& B = p.vec("hydro.damping");
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) o.damping(i, j) = B[6 * i + j];
  if (!p.text("hydro.database").empty()) {
    // The hull's own radiation damping at the wave frequency, every mode (surge and pitch too).
    hydrodb::HydroDatabase db = hydrodb::read_database(CumminsModel::database_path(m));
    const std::string what = m.source + ": hydro.database " + db.source;
    db.validate(what);
    const double w = 2 * kPi * m.wave_spec.frequency_hz;
    o.damping = db.damping_at(w);
    // ... and the added mass at that frequency over its infinite-frequency value, and the
    // scattering force: the linear parts the Froude-Krylov pressure lacks.
    o.added_mass_increment = db.added_mass_at(w) - db.added_mass_inf;
    if (m.waves.enabled()) {
      if (db.excitation_fk.empty())
        throw InputError(what +
                         " has no Froude-Krylov part of the excitation (needed for its "
                         "scattering part)");
      o.scattering = component_excitation(db, m.waves, true, what);
      if (p.text("hydro.fk_drift") == "database")
        o.drift = component_drift(db, m.waves, true, what, "hydro.fk_drift = \"none\"");
    }
  }
  o.added_mass_interval = static_cast<int>(p.integer("hydro.added_mass_interval"));
  o.tangent_plane = p.text("hydro.added_mass_plane") == "local-tangent";
  o.added_mass_rate = p.flag("hydro.added_mass_rate");
  o.far_factor = p.real("hydro.far_field_factor");
  o.damping_mean_time = p.real("hydro.damping_mean_time");
  return o;
}

FroudeKrylovModel::FroudeKrylovModel(const Model& m)
    : FroudeKrylovModel(m, m.hull.geometry->mesh, FkOptions::from(m)) {}

FroudeKrylovModel::FroudeKrylovModel(const Model& m, geom::PanelMesh hull, const FkOptions& opt)
    : waves_(m.waves), hull_(std::move(hull)), opt_(opt) {
  curved_ = make_curved_hull(hull_);
  fill_face_cache(curved_, opt_.far_factor, cache_);
  init_.t = 0;
  init_.position = m.init_position;
  init_.orientation = quat_from_euler(m.init_euler.x(), m.init_euler.y(), m.init_euler.z());
  init_.R = init_.orientation.toRotationMatrix();
  init_.v = m.init_velocity;
  init_.w = m.init_angular_velocity;
}

std::vector<LoadPart> FroudeKrylovModel::load_parts() const {
  return {{"hydrostatic", true, "-rho g z on the wetted surface (body exact)"},
          {"froude_krylov", true, "incident-wave pressure on the wetted surface"},
          {"drag", true, "viscous drag (hydro.drag_*)"},
          {"linear_damping", true,
           "-B (nu - mean nu), inertial axes (hydro.damping, hydro.damping_mean_time)"},
          {"added_mass_coupling", true, "Kirchhoff force -C_A(nu) nu of the added mass"},
          {"added_mass_rate", true, "-(dA/dt) nu: momentum change of the changing added mass"},
          {"scattering", true, "database scattering excitation X - X_FK (hydro.database)"},
          {"added_mass_frame", true,
           "-dA_b (w x v, 0): the database's A(w) - A(inf) in inertial axes (hydro.database)"},
          {"drift", true,
           "the disturbance's mean drift force from the database (hydro.fk_drift, "
           "hydro.database)"}};
}

void FroudeKrylovModel::initial_state(double* y) const {
  std::fill(y, y + state_size(), 0.0);
  Eigen::Map<Mat6> A(y);
  A = compute_added_mass(init_).matrix;
  y[kTimes] = init_.t;
  y[kSamples] = 1;
  Vec6 nu;
  nu << init_.R * init_.v, init_.R * init_.w;
  Eigen::Map<Vec6>(y + kMean1) = nu;
  Eigen::Map<Vec6>(y + kMean2) = nu;
  Eigen::Map<Vec2>(y + kSlow1) = init_.position.head<2>();
  Eigen::Map<Vec2>(y + kSlow2) = init_.position.head<2>();
}

Vec6 FroudeKrylovModel::damping_wrench(const Vec6& nu, const Vec6& mean) const {
  if (opt_.damping_mean_time > 0) return -opt_.damping * (nu - mean);
  return -opt_.damping * nu;
}

FroudeKrylovModel::AddedMassAt FroudeKrylovModel::added_mass_at(const double* y, double t) const {
  const int n = static_cast<int>(std::lround(y[kSamples]));
  const Eigen::Map<const Mat6> A0(y), A1(y + kPrev), A2(y + kPrev2);
  if (!opt_.added_mass_rate || n < 2) return {A0, Mat6::Zero()};
  const double t0 = y[kTimes], t1 = y[kTimes + 1], t2 = y[kTimes + 2];
  // A and dA/dt from one interpolant through the samples, read one sample interval late
  // (s = t - (t0 - t1) lies between the two newest samples), so that the momentum A nu whose
  // rate the force is stays one continuous function of time across the sample updates. The
  // newest sample held with the interpolant's slope at t (before 2026-12-25) is not the
  // derivative of anything: over an oscillation it left a mean force (docs/physics.md
  // "Froude-Krylov model"); an extrapolated A on the left-hand side is not safe.
  const double s = t - (t0 - t1);
  if (n == 2) {
    const Mat6 slope = (A0 - A1) / (t0 - t1);
    return {A1 + slope * (s - t1), slope};
  }
  // Lagrange basis values and derivatives at s for the nodes t0 (newest), t1, t2.
  const double v0 = (s - t1) * (s - t2) / ((t0 - t1) * (t0 - t2));
  const double v1 = (s - t0) * (s - t2) / ((t1 - t0) * (t1 - t2));
  const double v2 = (s - t0) * (s - t1) / ((t2 - t0) * (t2 - t1));
  const double l0 = ((s - t1) + (s - t2)) / ((t0 - t1) * (t0 - t2));
  const double l1 = ((s - t0) + (s - t2)) / ((t1 - t0) * (t1 - t2));
  const double l2 = ((s - t0) + (s - t1)) / ((t2 - t0) * (t2 - t1));
  return {v0 * A0 + v1 * A1 + v2 * A2, l0 * A0 + l1 * A1 + l2 * A2};
}

void FroudeKrylovModel::wet_surface(const BodyKinematics& b, WetSurface& wet) const {
  transform_points(hull_.vertices, b.R, b.position, pts_);
  clip_mesh(pts_, hull_.faces, WaveLevel(waves_, b.t), wet);
}

AddedMassResult FroudeKrylovModel::compute_added_mass(const BodyKinematics& b) const {
  // The impulsive problem's free surface: a plane through the incident surface above the origin.
  Vec3 p0(b.position.x(), b.position.y(), 0.0), n = Vec3::UnitZ();
  if (opt_.tangent_plane && waves_.enabled()) {
    WaveSurface s = waves_.surface(b.position.x(), b.position.y(), b.t);
    p0.z() = s.eta;
    n = Vec3(-s.grad.x(), -s.grad.y(), 1.0).normalized();
  }
  PlaneLevel plane(p0, n);
  transform_points(hull_.vertices, b.R, b.position, pts_);
  WetSurface wet;
  clip_mesh(pts_, hull_.faces, plane, wet);
  InfluenceOptions io;
  io.far_factor = opt_.far_factor;
  io.image = true;
  io.image_point = p0;
  io.image_normal = n;
  CurvedWet cw;
  cw.build(wet, curved_, b.R, b.position);
  io.curved = &cw;
  io.cache = &cache_;
  AddedMassResult r = added_mass(wet, b.position, opt_.rho, io);
  r.matrix = to_body_axes(r.matrix, b.R);
  r.raw = to_body_axes(r.raw, b.R);
  return r;
}

void FroudeKrylovModel::evaluate(const BodyKinematics& b, const double* y, HydroOutput& out,
                                 double* ydot) {
  out = HydroOutput{};
  if (ydot) std::fill(ydot, ydot + state_size(), 0.0);
  Mat6 Adot = Mat6::Zero();
  if (y) {
    const AddedMassAt a = added_mass_at(y, b.t);
    A_ = a.value;
    Adot = a.rate;
  } else if (!have_A_) {
    A_ = compute_added_mass(b).matrix;
    have_A_ = true;
    ++updates_;
  }
  wet_surface(b, wet_);
  const Mat3 Rt = b.R.transpose();
  auto to_body = [&](const Vec6& f) {
    Vec6 r;
    r << Rt * f.head<3>(), Rt * f.tail<3>();
    return r;
  };
  PressureLoads L = incident_pressure_loads(wet_, waves_, b.t, b.position, opt_.pressure);
  out.wrench_hydrostatic = to_body(L.hydrostatic);
  out.wrench_froude_krylov = to_body(L.froude_krylov);
  DragResult d = viscous_drag(wet_, b.position, b.R * b.v, b.R * b.w, &waves_, b.t, opt_.drag);
  Vec6 nu;
  nu << b.v, b.w;
  // Linear radiation damping in inertial axes on the oscillation about the slow mean velocity
  // (docs/physics.md "Froude-Krylov model": a heave damping in body axes tilts with the pitch
  // into a mean surge force; a wave-frequency damping does not resist a steady drift).
  Vec6 nu_i, mean = Vec6::Zero();
  nu_i << b.R * b.v, b.R * b.w;
  // Without a state: a body at rest on average, at its initial position. Without the filter
  // (damping_mean_time = 0) the damping takes the whole velocity and the phase the position.
  const double tau = opt_.damping_mean_time;
  Vec2 slow = tau > 0 ? Vec2(init_.position.head<2>()) : Vec2(b.position.head<2>());
  if (y && tau > 0) {
    mean = low_pass2<6>(y, ydot, kMean1, kMean2, nu_i, tau);
    slow = low_pass2<2>(y, ydot, kSlow1, kSlow2, b.position.head<2>(), tau);
  }
  const Vec6 scattering = to_body(linear_excitation(opt_.scattering, waves_, b.t, slow));
  // The database's A(w) - A(inf), constant in inertial axes: -dA_b nu_b' on the left-hand side
  // and -dA_b (w x v, 0), the rate of the inertial axes seen from the body (as cummins' A_inf).
  const Mat6 dA = to_body_axes(opt_.added_mass_increment, b.R);
  Vec6 transport;
  transport << b.w.cross(b.v), Vec3::Zero();
  const Vec6 frame = -dA * transport;
  const Vec6 drift = to_body(drift_force(opt_.drift, waves_, b.t, slow));
  const Vec6 damping = to_body(damping_wrench(nu_i, mean));
  out.wrench_damping = to_body(d.wrench) + damping;
  // Kirchhoff force of the added mass: -C_A(nu) nu with the momenta (P, H) = A nu.
  const Vec6 ph = A_ * nu;
  Vec6 kirch;
  kirch << -b.w.cross(ph.head<3>()), -b.v.cross(ph.head<3>()) - b.w.cross(ph.tail<3>());
  // d(A nu)/dt = A nu_dot + (dA/dt) nu: the second part, -(dA/dt) nu, on the right-hand side.
  const Vec6 rate = -Adot * nu;
  out.wrench = out.wrench_hydrostatic + out.wrench_froude_krylov + out.wrench_damping + kirch +
               rate + scattering + frame + drift;
  out.parts = {out.wrench_hydrostatic,
               out.wrench_froude_krylov,
               to_body(d.wrench),
               damping,
               kirch,
               rate,
               scattering,
               frame,
               drift};
  out.wrench_froude_krylov += scattering;
  out.added_mass = A_ + dA;
  out.wetted_area = wet_.area();
  // Displaced volume: buoyancy-equivalent volume of the hydrostatic force.
  out.displaced_volume = L.hydrostatic(2) / (opt_.rho * opt_.g);
}

void FroudeKrylovModel::on_step_accepted(const BodyKinematics& b, double* y) {
  if (!y) return;
  y[36] += 1;
  const long steps = std::lround(y[36]);
  if (opt_.added_mass_interval > 0 && steps % opt_.added_mass_interval == 0) {
    // Shift the samples: newest -> previous -> the one before.
    std::copy(y + kPrev, y + kPrev + 36, y + kPrev2);
    std::copy(y, y + 36, y + kPrev);
    y[kTimes + 2] = y[kTimes + 1];
    y[kTimes + 1] = y[kTimes];
    Eigen::Map<Mat6> A(y);
    A = compute_added_mass(b).matrix;
    y[kTimes] = b.t;
    y[kSamples] = std::min(3.0, y[kSamples] + 1);
    ++updates_;
  }
}

void FroudeKrylovModel::fill_snapshot(const BodyKinematics& b, const double*,
                                      FrameSnapshot& snap) const {
  WetSurface wet;
  wet_surface(b, wet);
  wetted_panels(wet, waves_, b.t, opt_.pressure, snap);
}

}  // namespace bs::hydro
