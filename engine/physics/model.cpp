// Building the immutable Model from validated parameters.
#include "physics/model.hpp"

#include "core/error.hpp"
#include "physics/hydro_registry.hpp"

namespace bs {

Vec3 PendulumProps::position(double e) const {
  return pivot + arm * plane * Vec3(std::cos(e), std::sin(e), 0.0);
}

Vec3 PendulumProps::d_position(double e) const {
  return arm * plane * Vec3(-std::sin(e), std::cos(e), 0.0);
}

Vec6 ExternalLoad::at(double t) const {
  double c = omega > 0 ? std::cos(omega * t) : 1.0;
  Vec6 f;
  f << c * force, c * moment;
  return f;
}

Vec6 ExternalLoad::at(double t, const Vec3& position, const Mat3& R, const Vec3& v) const {
  Vec6 f = at(t);
  if (mooring_stiffness > 0 || mooring_damping > 0) {
    const Vec3 V = R * v;
    const Vec3 F(-mooring_stiffness * (position.x() - anchor.x()) - mooring_damping * V.x(),
                 -mooring_stiffness * (position.y() - anchor.y()) - mooring_damping * V.y(), 0.0);
    f.head<3>() += R.transpose() * F;
  }
  return f;
}

Quat quat_from_euler(double roll, double pitch, double yaw) {
  return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

Vec3 euler_from_quat(const Quat& q) {
  double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  double s = std::clamp(2 * (w * y - z * x), -1.0, 1.0);
  double pitch = std::asin(s);
  double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return Vec3(roll, pitch, yaw);
}

static Vec3 v3(const std::vector<double>& a) {
  return Vec3(a[0], a[1], a[2]);
}

namespace {
bool same_hull(const Scenario& a, const Scenario& b) {
  for (const auto& spec : a.table().all())
    if (spec.section() == "hull" && a.value(spec.key) != b.value(spec.key)) return false;
  return true;
}
}  // namespace

Model Model::build(const Scenario& p, const std::string& source, const Model* previous) {
  Model m;
  m.params = p;
  m.source = source;
  m.gravity = p.real("environment.gravity");
  m.rho = p.real("environment.water_density");
  m.depth = p.real("environment.depth");

  const std::string& wave_type = p.text("waves.type");
  m.wave_spec.enabled = wave_type != "none";
  m.wave_spec.frequency_hz = p.real("waves.frequency_hz");
  m.wave_spec.amplitude = p.real("waves.amplitude");
  m.wave_spec.direction_rad = p.real("waves.direction_deg") * kDegToRad;
  m.wave_spec.ramp_periods = p.real("waves.ramp_periods");
  m.wave_spec.gravity = m.gravity;
  m.wave_spec.depth = m.depth;
  if (m.wave_spec.enabled && m.gravity <= 0)
    throw InputError(source + ": waves need environment.gravity > 0");
  m.sea.type = wave_type;
  if (wave_type == "group") {
    WaveGroup& g = m.wave_spec.group;
    g.on = true;
    g.overshoot = p.real("waves.group_overshoot");
    g.leading = p.real("waves.group_leading_periods");
    g.steady = p.real("waves.group_steady_periods");
    g.trailing = p.real("waves.group_trailing_periods");
  } else if (wave_type != "none" && wave_type != "regular") {
    m.sea = build_sea_state(p, source, m.wave_spec);
  }
  m.waves = Waves(m.wave_spec);

  m.hull.shape = p.text("hull.shape");
  m.hull.radius = p.real("hull.radius");
  m.hull.freeboard = p.real("hull.freeboard");
  m.hull.file = p.text("hull.file");
  m.hull.mass = p.real("hull.mass");
  m.hull.cg = v3(p.vec("hull.cg"));
  if (m.hull.shape == "mesh" && m.hull.file.empty())
    throw InputError(source + ": hull.shape = \"mesh\" needs hull.file (a mesh file path)");
  const auto& I = p.vec("hull.inertia");
  Mat3 inertia;
  inertia << I[0], I[1], I[2], I[3], I[4], I[5], I[6], I[7], I[8];
  if (inertia.isZero(0)) {
    Vec3 k = v3(p.vec("hull.gyration_radii"));
    inertia = (m.hull.mass * k.cwiseProduct(k)).asDiagonal();
    if ((k.array() <= 0).any())
      throw InputError(source + ": hull.gyration_radii must all be > 0 when hull.inertia is zero");
  } else {
    if ((inertia - inertia.transpose()).norm() > 1e-12 * inertia.norm())
      throw InputError(source + ": hull.inertia must be symmetric");
    Eigen::SelfAdjointEigenSolver<Mat3> es(inertia);
    Vec3 ev = es.eigenvalues();
    if (ev.minCoeff() <= 0) throw InputError(source + ": hull.inertia must be positive definite");
    // Triangle inequality of principal moments (a physical body).
    if (ev(0) + ev(1) < ev(2) * (1 - 1e-9))
      throw InputError(source +
                       ": hull.inertia violates the triangle inequality of principal moments");
  }
  m.hull.inertia_cg = inertia;
  if (previous && previous->hull.geometry && previous->source == source &&
      same_hull(previous->params, p))
    m.hull.geometry = previous->hull.geometry;
  else
    m.hull.geometry = std::make_shared<const geom::HullPanels>(geom::build_hull_panels(p, source));

  m.pendulum.enabled = p.flag("pendulum.enabled");
  m.pendulum.mass = p.real("pendulum.mass");
  m.pendulum.arm = p.real("pendulum.arm_length");
  m.pendulum.pivot = v3(p.vec("pendulum.pivot"));
  m.pendulum.plane_angle = p.real("pendulum.plane_angle_deg") * kDegToRad;
  m.pendulum.plane = Eigen::AngleAxisd(m.pendulum.plane_angle, Vec3::UnitX()).toRotationMatrix();
  m.pendulum.initial_angle = p.real("pendulum.initial_angle");
  m.pendulum.initial_rate = p.real("pendulum.initial_rate");
  if (m.pendulum.enabled && m.pendulum.mass <= 0)
    throw InputError(source + ": pendulum.mass must be > 0 when pendulum.enabled = true");

  const std::string& pto = p.text("pto.type");
  m.pto.type = pto == "hysteresis" ? PtoType::Hysteresis
               : pto == "linear"   ? PtoType::Linear
                                   : PtoType::None;
  m.pto.torque = p.real("pto.torque");
  m.pto.damping = p.real("pto.damping");

  m.external.force = v3(p.vec("external.force"));
  m.external.moment = v3(p.vec("external.moment"));
  m.external.omega = p.real("external.frequency_rad_s");
  m.external.mooring_stiffness = p.real("external.mooring_stiffness");
  m.external.mooring_damping = p.real("external.mooring_damping");

  m.hydro_model = p.text("hydro.model");
  m.pitch_phase_lag = p.real("hydro.pitch_phase_lag_deg") * kDegToRad;
  if (m.hydro_model == "prescribed" && !m.pendulum.enabled)
    throw InputError(source +
                     ": hydro.model = \"prescribed\" integrates only the pendulum; "
                     "set pendulum.enabled = true");

  const std::string position_word = p.word("initial.position");
  if (position_word.empty()) m.init_position = v3(p.vec("initial.position"));
  m.external.anchor = m.init_position.head<2>();
  m.init_euler = v3(p.vec("initial.euler_deg")) * kDegToRad;
  m.init_velocity = v3(p.vec("initial.velocity"));
  m.init_angular_velocity = v3(p.vec("initial.angular_velocity"));

  m.duration = p.real("solver.duration");
  double dt = p.real("solver.dt");
  m.dt = dt > 0 ? dt : m.waves.period() / static_cast<double>(p.integer("solver.steps_per_period"));
  // A step too coarse for the integrator to follow the wave: refused with the largest allowed
  // (the solver.steps_per_period minimum, 4 steps per wave period); 4-20 steps run with a
  // warning (RunAnalysis::step_warning).
  if (dt > 0 && m.waves.enabled() && m.waves.period() / dt < 4.0) {
    char b[240];
    std::snprintf(b, sizeof b,
                  ": solver.dt = %.4g s is %.3g steps per wave period (%.4g s); at least 4 are "
                  "needed and 20 or more for means to trust: allowed solver.dt <= %.4g s",
                  dt, m.waves.period() / dt, m.waves.period(), m.waves.period() / 4.0);
    throw InputError(source + b);
  }
  if (m.dt > m.duration && m.duration > 0)
    throw InputError(source + ": solver.dt (" + std::to_string(m.dt) +
                     " s) is longer than solver.duration");
  m.integrator = p.text("solver.integrator") == "rk4" ? Integrator::RK4 : Integrator::AB4;
  {
    const std::string eh = p.text("solver.event_hydro");  // a declared choice: one of three
    m.event_hydro = eh == "interpolated" ? Model::EventHydro::Interpolated
                    : eh == "evaluated"  ? Model::EventHydro::Evaluated
                                         : Model::EventHydro::Auto;
  }
  m.output_dir = p.text("output.dir");
  m.output_rate = p.real("output.rate_hz");

  // initial.position = "equilibrium" (or "auto" with a mesh hull): the calm-water equilibrium
  // heave at the initial orientation, from the hydro model's hydrostatics.
  if (position_word == "equilibrium" || (position_word == "auto" && m.hull.shape == "mesh")) {
    const HydroModelInfo* info = find_hydro_model(m.hydro_model);
    if (info && info->equilibrium_heave) {
      m.init_position = Vec3::Zero();
      m.init_position.z() = info->equilibrium_heave(m);
      m.init_at_equilibrium = true;
    } else if (position_word == "equilibrium") {
      throw InputError(source +
                       ": initial.position = \"equilibrium\" needs a hydro model with a "
                       "restoring force; hydro.model = \"" +
                       m.hydro_model + "\" has none (give initial.position = [x, y, z])");
    }
  }

  m.marker_count = static_cast<int>(p.integer("markers.count"));
  m.marker_spacing = p.real("markers.spacing");
  const auto& ms = p.vec("markers.start");
  m.marker_start = Vec2(ms[0], ms[1]);
  if (m.marker_count > 0 && !m.waves.enabled())
    throw InputError(source + ": markers.count > 0 needs waves (waves.type other than \"none\")");
  return m;
}

}  // namespace bs
