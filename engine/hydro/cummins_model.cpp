// The "cummins" hydro model; see cummins_model.hpp.
#include "hydro/cummins_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "core/param_decl.hpp"
#include "core/resources.hpp"
#include "hydro/added_mass.hpp"
#include "hydro/hydrostatics.hpp"
#include "hydro/low_pass.hpp"
#include "hydro/options.hpp"
#include "hydrodb/capytaine_nc.hpp"

namespace bs::hydro {
namespace {
using hydrodb::Cplx;

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

// Index of the database direction nearest to `dir` (rad) and the angle from it to `dir`;
// InputError when more than 2 degrees off, unless the hull is a body of revolution.
std::pair<int, double> direction_index(const hydrodb::HydroDatabase& db, double dir,
                                       const std::string& what) {
  int best = -1;
  double dmin = 1e9;
  for (int b = 0; b < db.nb(); ++b) {
    const double d = std::abs(std::remainder(db.beta[b] - dir, 2 * kPi));
    if (d < dmin) dmin = d, best = b;
  }
  if (best >= 0 && (dmin <= 2 * kDegToRad || db.axisymmetric))
    return {best, std::remainder(dir - db.beta[best], 2 * kPi)};
  throw InputError(what + ": the waves' direction " + fmt(dir / kDegToRad) +
                   " deg is not in the database (nearest " +
                   (best < 0 ? std::string("none") : fmt(db.beta[best] / kDegToRad)) +
                   " deg) and the hull is not marked a body of revolution; run `buoyscope bem "
                   "--beta` with it");
}

// Forces and moments of a body of revolution turned by `angle` about z.
template <class V>
V turned(const V& x, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  V r = x;
  for (int o : {0, 3}) {
    r(o) = c * x(o) - s * x(o + 1);
    r(o + 1) = s * x(o) + c * x(o + 1);
  }
  return r;
}

// The drift coefficient at w: the free body's (the body moves), the fixed body's when that is
// all there is; with `disturbance_only` less its Froude-Krylov part (the model integrates the
// incident pressure on the wetted hull itself and so has that part already).
Vec6 drift_at(const hydrodb::HydroDatabase& db, int ib, double w, bool disturbance_only) {
  const bool free = !db.drift_free_near.empty();
  const auto& near = (free ? db.drift_free_near : db.drift_fixed_near).at(ib);
  const auto* fk =
      disturbance_only ? &(free ? db.drift_free_fk : db.drift_fixed_fk).at(ib) : nullptr;
  auto at = [&](size_t k) { return Vec6(near[k] - (fk ? (*fk)[k] : Vec6::Zero())); };
  const auto& om = db.omega;
  if (w <= om.front()) return at(0);
  if (w >= om.back()) return at(om.size() - 1);
  const int i = static_cast<int>(std::upper_bound(om.begin(), om.end(), w) - om.begin()) - 1;
  const double s = (w - om[i]) / (om[i + 1] - om[i]);
  return (1 - s) * at(i) + s * at(i + 1);
}
}  // namespace

std::vector<hydrodb::Vec6c> component_excitation(const hydrodb::HydroDatabase& db,
                                                 const Waves& waves, bool scattering_only,
                                                 const std::string& what) {
  std::vector<hydrodb::Vec6c> out;
  const auto& comps = waves.components();
  for (const WaveComponent& c : comps) {
    const auto [ib, turn] = direction_index(db, std::atan2(c.dir.y(), c.dir.x()), what);
    if (comps.size() == 1 &&
        (c.omega < db.omega.front() * (1 - 1e-4) || c.omega > db.omega.back() * (1 + 1e-4)))
      throw InputError(what + ": the wave frequency " + fmt(c.omega) + " rad/s is outside its " +
                       fmt(db.omega.front()) + " - " + fmt(db.omega.back()) + " rad/s");
    hydrodb::Vec6c X = db.excitation_at(c.omega, ib);
    if (scattering_only) X -= db.excitation_fk_at(c.omega, ib);
    out.push_back(turned(X, turn));
  }
  return out;
}

std::vector<Vec6> component_drift(const hydrodb::HydroDatabase& db, const Waves& waves,
                                  bool disturbance_only, const std::string& what,
                                  const std::string& option) {
  if (db.drift_fixed_near.empty() && db.drift_free_near.empty())
    throw InputError(what + " has no mean drift coefficients: use " + option);
  if (disturbance_only &&
      (db.drift_free_near.empty() ? db.drift_fixed_fk : db.drift_free_fk).empty())
    throw InputError(what +
                     " has no Froude-Krylov part of its mean drift (a file not made by "
                     "`buoyscope bem`, or by an older one): a model that integrates the incident "
                     "pressure on the wetted hull has that part itself, so the whole coefficient "
                     "would count it twice; use " +
                     option + " or make the database again with `buoyscope bem`");
  std::vector<Vec6> out;
  for (const WaveComponent& c : waves.components()) {
    const auto [ib, turn] = direction_index(db, std::atan2(c.dir.y(), c.dir.x()), what);
    out.push_back(turned(drift_at(db, ib, c.omega, disturbance_only), turn));
  }
  return out;
}

Vec6 drift_force(const std::vector<Vec6>& c, const Waves& waves, double t, const Vec2& slow) {
  const auto& comps = waves.components();
  if (c.empty() || comps.empty()) return Vec6::Zero();
  const double r = waves.ramp(t);
  if (comps.size() == 1) return comps[0].amplitude * comps[0].amplitude * r * r * c[0];
  // Newman: F_i = 2 sgn(c_i) (sum_c a_c sqrt|c_i(w_c)| cos th_c)^2, sgn from the mean coefficient.
  Vec6 F = Vec6::Zero();
  for (int i : {0, 1, 5}) {
    double s = 0, mean = 0;
    for (size_t k = 0; k < comps.size(); ++k) {
      const WaveComponent& w = comps[k];
      const double th = w.omega * t - w.k * w.dir.dot(slow) - w.phase;
      s += w.amplitude * r * std::sqrt(std::abs(c[k](i))) * std::cos(th);
      mean += w.amplitude * w.amplitude * c[k](i);
    }
    F(i) = 2 * (mean < 0 ? -1.0 : 1.0) * s * s;
  }
  return F;
}

Vec6 linear_excitation(const std::vector<hydrodb::Vec6c>& x_c, const Waves& waves, double t,
                       const Vec2& slow) {
  Vec6 F = Vec6::Zero();
  const auto& comps = waves.components();
  const double r = waves.ramp(t);
  for (size_t c = 0; c < comps.size() && c < x_c.size(); ++c) {
    const WaveComponent& w = comps[c];
    const double th = w.omega * t - w.k * w.dir.dot(slow) - w.phase;
    const Cplx e = w.amplitude * r * Cplx(std::cos(th), std::sin(th));
    for (int i = 0; i < 6; ++i) F(i) += (x_c[c](i) * e).real();
  }
  return F;
}

std::string CumminsModel::database_path(const Model& m) {
  namespace fs = std::filesystem;
  const std::string file = m.params.text("hydro.database");
  if (file.empty())
    throw InputError(m.source +
                     ": hydro.model = \"cummins\" needs hydro.database (a BEMIO .h5 "
                     "file; `buoyscope bem SCENARIO --out FILE.h5 --omega ...` makes one)");
  fs::path f(file);
  if (!f.is_relative()) return f.string();
  if (!m.source.empty()) {
    const fs::path beside = fs::path(m.source).parent_path() / f;
    if (fs::exists(beside)) return beside.string();
  }
  if (fs::exists(f)) return f.string();
  // A shipped database by its file name (a shipped scenario's text copied or read elsewhere).
  std::string looked =
      (m.source.empty() ? std::string() : (fs::path(m.source).parent_path() / f).string() + ", ") +
      f.string();
  for (const auto& dir : resource_dirs()) {
    const fs::path shipped = fs::path(dir) / "databases" / f.filename();
    if (fs::exists(shipped)) return shipped.string();
    looked += ", " + shipped.string();
  }
  throw InputError((m.source.empty() ? std::string("scenario") : m.source) + ": hydro.database \"" +
                   file + "\" not found (looked at " + looked + ")");
}

CumminsModel::CumminsModel(const Model& m)
    : CumminsModel(m, hydrodb::read_database(database_path(m))) {}

CumminsModel::CumminsModel(const Model& m, hydrodb::HydroDatabase db)
    : db_(std::move(db)), waves_(m.waves), hull_(m.hull.geometry->mesh) {
  const Scenario& p = m.params;
  const std::string what = m.source + ": hydro.database " + (db_.source.empty() ? "" : db_.source);
  db_.validate(what);
  rho_ = m.rho;
  g_ = m.gravity;
  const std::string r = p.text("hydro.cummins.restoring");
  restoring_ = r == "linear" ? Restoring::Linear : r == "calm" ? Restoring::Calm : Restoring::Wave;
  drift_ = p.text("hydro.cummins.drift") == "database";
  drag_on_ = p.flag("hydro.cummins.drag");
  drag_ = drag_options(m);
  pressure_ = pressure_options(m);
  mean_time_ = p.real("hydro.damping_mean_time");
  init_position_ = m.init_position;
  const Mat3 R0 =
      quat_from_euler(m.init_euler.x(), m.init_euler.y(), m.init_euler.z()).toRotationMatrix();
  init_nu_ << R0 * m.init_velocity, R0 * m.init_angular_velocity;
  // The database was made at the calm-water equilibrium of a displacement: the same mass here.
  const double displaced = db_.rho * db_.volume, mass = m.total_mass();
  if (db_.volume > 0 && std::abs(displaced - mass) > 0.01 * mass)
    throw InputError(what + " was made for a displacement of " + fmt(displaced) +
                     " kg; this scenario floats " + fmt(mass) +
                     " kg: make the database again with `buoyscope bem` for this hull");
  if (std::abs(db_.rho - rho_) > 1e-6 * rho_)
    throw InputError(what + ": its water density " + fmt(db_.rho) +
                     " kg/m^3 is not the "
                     "scenario's " +
                     fmt(rho_));
  // Radiation impulse response, truncated where it has died out.
  if (db_.irf.empty())
    hydrodb::impulse_response(db_, kPi / (8 * db_.omega.back()), 20 * 2 * kPi / db_.omega.front());
  const double tol = p.real("hydro.cummins.irf_tolerance");
  double peak = 0;
  for (const Mat6& K : db_.irf) peak = std::max(peak, K.cwiseAbs().maxCoeff());
  size_t last = 1;
  for (size_t k = 0; k < db_.irf.size(); ++k)
    if (db_.irf[k].cwiseAbs().maxCoeff() > tol * peak) last = k + 1;
  last = std::min(db_.irf.size(), last + 1);
  k_t_.assign(db_.irf_t.begin(), db_.irf_t.begin() + last);
  k_.assign(db_.irf.begin(), db_.irf.begin() + last);
  for (size_t k = 1; k < k_t_.size(); ++k)
    if (std::abs((k_t_[k] - k_t_[k - 1]) - (k_t_[1] - k_t_[0])) > 1e-6 * (k_t_[1] - k_t_[0]))
      throw InputError(what + ": the impulse response's times are not evenly spaced");
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) {
      bool any = false;
      for (const Mat6& K : k_) any = any || K(r, c) != 0;
      if (any) k_entries_.emplace_back(r, c);
    }
  grid_dt_ = m.dt;
  for (int j = 0; j * m.dt <= k_t_.back() + m.dt; ++j) k_grid_.push_back(kernel(j * m.dt));
  capacity_ = static_cast<int>(std::ceil(2 * k_t_.back() / m.dt)) + 4;
  fresh_history();
  if (capacity_ > 40000)
    throw InputError(what + ": the impulse response lasts " + fmt(k_t_.back()) + " s, " +
                     std::to_string(capacity_) +
                     " steps of history at solver.dt; raise "
                     "hydro.cummins.irf_tolerance");
  // Wave components: their excitation (scattering part only when the Froude-Krylov pressure is
  // integrated on the wetted hull) and drift coefficients.
  if (restoring_ == Restoring::Wave && db_.excitation_fk.empty())
    throw InputError(what +
                     " has no Froude-Krylov part of the excitation: use "
                     "hydro.cummins.restoring = \"calm\" or \"linear\"");
  x_c_ = component_excitation(db_, waves_, restoring_ == Restoring::Wave, what);
  if (drift_)
    drift_c_ = component_drift(db_, waves_, restoring_ == Restoring::Wave, what,
                               "hydro.cummins.drift = \"none\"");
  // Linear restoring at the database's rest pose: buoyancy-only stiffness (mass 0).
  const Equilibrium eq = equilibrium_heave(hull_, Mat3::Identity(), Vec3::Zero(), rho_, mass);
  rest_ = Vec3(0, 0, eq.heave);
  std::vector<Vec3> pts;
  transform_points(hull_.vertices, Mat3::Identity(), rest_, pts);
  WetSurface wet;
  clip_mesh(pts, hull_.faces, PlaneLevel(), wet);
  const Hydrostatics h = calm_water_hydrostatics(wet, rest_, rho_, g_, 0.0, rest_);
  c_buoyancy_ = h.stiffness;
  const Vec3 F0(0, 0, rho_ * g_ * h.volume);
  static_buoyancy_ << F0, (h.buoyancy_centre - rest_).cross(F0);
}

std::vector<LoadPart> CumminsModel::load_parts() const {
  return {
      {"hydrostatic", true,
       "restoring: linear -C xi or body-exact -rho g z (hydro.cummins.restoring)"},
      {"froude_krylov", true, "incident-wave pressure on the wetted hull (restoring = \"wave\")"},
      {"excitation", true, "database excitation X (its scattering part with restoring = \"wave\")"},
      {"radiation_memory", true, "-int K(t - s) x'(s) ds (database impulse response)"},
      {"added_mass_frame", true,
       "-A_inf (w x v, 0) in body axes: A_inf acts on the inertial acceleration"},
      {"drift", true, "mean drift from the database's coefficients (hydro.cummins.drift)"},
      {"drag", true, "viscous drag (hydro.drag_*; hydro.cummins.drag)"}};
}

void CumminsModel::initial_state(double* y) const {
  std::fill(y, y + state_size(), 0.0);
  y[kSlow1] = y[kSlow2] = init_position_.x();
  y[kSlow1 + 1] = y[kSlow2 + 1] = init_position_.y();
}

void CumminsModel::fresh_history() {
  ring_.assign(7 * static_cast<size_t>(capacity_), 0.0);
  head_ = 0;
  count_ = 1;
  ring_[0] = 0;  // t = 0
  Eigen::Map<Vec6>(ring_.data() + 1) = init_nu_;
}

namespace {
struct CumminsMemo final : HydroMemo {
  std::vector<double> ring;
  int head = 0, count = 0;
};
}  // namespace

std::shared_ptr<const HydroMemo> CumminsModel::memo() const {
  auto m = std::make_shared<CumminsMemo>();
  m->ring = ring_;
  m->head = head_;
  m->count = count_;
  return m;
}

void CumminsModel::restore(const BodyKinematics&, const double*, const HydroMemo* memo) {
  const auto* m = dynamic_cast<const CumminsMemo*>(memo);
  if (!m || m->ring.size() != ring_.size()) {
    fresh_history();
    return;
  }
  ring_ = m->ring;
  head_ = m->head;
  count_ = m->count;
}

void CumminsModel::declare_params(ParamTable& t) {
  using namespace decl;
  choice(t, "hydro.cummins.restoring", "calm", {"wave", "calm", "linear"},
         "cummins: restoring and incident pressure - wave: body-exact hydrostatics and "
         "Froude-Krylov pressure on the hull clipped at the incident surface (the database's "
         "scattering part of the excitation); calm: body-exact hydrostatics below z = 0 and the "
         "database's whole excitation; linear: static buoyancy - C xi and the whole excitation");
  choice(t, "hydro.cummins.drift", "database", {"none", "database"},
         "cummins: mean wave drift force from the database's free-body coefficients (fixed-body "
         "where it has none; regular: A^2 c(w); irregular: Newman's approximation; with "
         "restoring = wave less their Froude-Krylov part, which the model integrates) or none");
  flag(t, "hydro.cummins.drag", true, "cummins: viscous drag as the panel models (hydro.drag_*)");
  real(t, "hydro.cummins.irf_tolerance", "", 1e-3, 0.0, 0.5,
       "cummins: the impulse response K(t) is cut where |K| stays below this fraction of its peak");
}

Mat6 CumminsModel::kernel(double s) const {
  if (s < 0 || s > k_t_.back()) return Mat6::Zero();
  const double dt = k_t_[1] - k_t_[0];
  const size_t i = std::min(k_t_.size() - 2, static_cast<size_t>(s / dt));
  const double u = (s - k_t_[i]) / dt;
  return (1 - u) * k_[i] + u * k_[i + 1];
}

Vec6 CumminsModel::memory_force(double t, const Vec6& nu) const {
  const int count = count_, head = head_;
  // Trapezoid over (t, nu), then the accepted steps from the newest back.
  // K(s) v over the entries of K that are not all zero; K(s) from the step grid when s is a
  // whole number of steps (to 1e-9 of a step), else interpolated.
  auto apply = [this](double s, const double* v) {
    const double js = s / grid_dt_;
    const long j = std::lround(js);
    Mat6 Ki;
    const Mat6* K = &Ki;
    if (std::abs(js - j) <= 1e-9 && j >= 0 && j < static_cast<long>(k_grid_.size()))
      K = &k_grid_[j];
    else
      Ki = kernel(s);
    Vec6 f = Vec6::Zero();
    for (const auto& [r, c] : k_entries_) f(r) += (*K)(r, c) * v[c];
    return f;
  };
  Vec6 I = Vec6::Zero();
  double t_prev = t;
  Vec6 f_prev = apply(0.0, nu.data());
  for (int n = 0; n < count; ++n) {
    const double* slot = ring_.data() + 7 * ((head - n + capacity_) % capacity_);
    const double tk = slot[0];
    if (tk > t_prev) continue;  // a step ahead of an intermediate stage time
    const double s = t - tk;
    const Vec6 f = apply(s, slot + 1);
    I += 0.5 * (t_prev - tk) * (f + f_prev);
    t_prev = tk;
    f_prev = f;
    if (s > k_t_.back()) break;
  }
  return -I;
}

Vec6 CumminsModel::excitation(double t, const Vec2& slow) const {
  return linear_excitation(x_c_, waves_, t, slow);
}

Vec6 CumminsModel::drift(double t, const Vec2& slow) const {
  return drift_ ? drift_force(drift_c_, waves_, t, slow) : Vec6::Zero();
}

Vec6 CumminsModel::linear_restoring(const BodyKinematics& b) const {
  const Eigen::AngleAxisd aa(b.R);
  Vec6 xi;
  xi << 0, 0, b.position.z() - rest_.z(), aa.angle() * aa.axis();
  return static_buoyancy_ - c_buoyancy_ * xi;
}

void CumminsModel::evaluate(const BodyKinematics& b, const double* y, HydroOutput& out,
                            double* ydot) {
  out = HydroOutput{};
  if (ydot) std::fill(ydot, ydot + state_size(), 0.0);
  Vec6 nu;
  nu << b.R * b.v, b.R * b.w;
  Vec2 slow = init_position_.head<2>();
  if (y && mean_time_ > 0)
    slow = low_pass2<2>(y, ydot, kSlow1, kSlow2, b.position.head<2>(), mean_time_);
  Vec6 hs = Vec6::Zero(), fk = Vec6::Zero(), drag = Vec6::Zero();
  const bool clip = restoring_ != Restoring::Linear || drag_on_;
  if (clip) {
    transform_points(hull_.vertices, b.R, b.position, pts_);
    if (restoring_ == Restoring::Calm)
      clip_mesh(pts_, hull_.faces, PlaneLevel(), wet_);
    else
      clip_mesh(pts_, hull_.faces, WaveLevel(waves_, b.t), wet_);
  }
  if (restoring_ == Restoring::Linear) {
    hs = linear_restoring(b);
  } else {
    const PressureLoads L = incident_pressure_loads(
        wet_, restoring_ == Restoring::Wave ? waves_ : calm_, b.t, b.position, pressure_);
    hs = L.hydrostatic;
    fk = L.froude_krylov;
  }
  if (drag_on_)
    drag = viscous_drag(wet_, b.position, nu.head<3>(), nu.tail<3>(), &waves_, b.t, drag_).wrench;
  const Vec6 exc = excitation(b.t, slow), mem = (y ? memory_force(b.t, nu) : Vec6::Zero()),
             dr = drift(b.t, slow);
  out.added_mass = to_body_axes(db_.added_mass_inf, b.R);
  // -A_inf d(nu_I)/dt in body axes is -A_b nu_b' (the dynamics' left-hand side) plus
  // -A_b (w x v, w x w = 0): the rate of the inertial axes seen from the body (docs/physics.md).
  Vec6 transport;
  transport << b.w.cross(b.v), Vec3::Zero();
  const Vec6 frame = -out.added_mass * transport;
  out.parts = {wrench_to_body(hs, b.R),
               wrench_to_body(fk, b.R),
               wrench_to_body(exc, b.R),
               wrench_to_body(mem, b.R),
               frame,
               wrench_to_body(dr, b.R),
               wrench_to_body(drag, b.R)};
  out.wrench = wrench_to_body(hs + fk + exc + mem + dr + drag, b.R) + frame;
  out.wrench_hydrostatic = out.parts[0];
  out.wrench_froude_krylov = wrench_to_body(fk + exc + dr, b.R);
  out.wrench_damping = wrench_to_body(mem + drag, b.R);
  out.wetted_area = clip ? wet_.area() : 0.0;
  out.displaced_volume = restoring_ == Restoring::Linear ? db_.volume : hs(2) / (rho_ * g_);
}

void CumminsModel::fill_snapshot(const BodyKinematics& b, const double*,
                                 FrameSnapshot& snap) const {
  std::vector<Vec3> pts;
  WetSurface wet;
  transform_points(hull_.vertices, b.R, b.position, pts);
  const bool wave = restoring_ == Restoring::Wave;
  if (wave)
    clip_mesh(pts, hull_.faces, WaveLevel(waves_, b.t), wet);
  else
    clip_mesh(pts, hull_.faces, PlaneLevel(), wet);
  wetted_panels(wet, wave ? waves_ : calm_, b.t, pressure_, snap);
}

void CumminsModel::on_step_accepted(const BodyKinematics& b, double* y) {
  if (!y) return;
  const int count = count_;
  const int head = count == 0 ? 0 : (head_ + 1) % capacity_;
  double* slot = ring_.data() + 7 * head;
  // A full ring whose oldest step is still inside K's length would cut the convolution short
  // (more accepted steps than 2 per solver step, e.g. many clutch events): refuse, never silent.
  if (count == capacity_ && b.t - slot[0] <= k_t_.back())
    throw ModelError("cummins: the radiation history holds " + std::to_string(capacity_) +
                     " steps, fewer than the " + fmt(k_t_.back()) +
                     " s of the impulse response need at this rate of accepted steps (t = " +
                     fmt(b.t) + " s); raise hydro.cummins.irf_tolerance or solver.dt");
  slot[0] = b.t;
  Eigen::Map<Vec3>(slot + 1) = b.R * b.v;
  Eigen::Map<Vec3>(slot + 4) = b.R * b.w;
  head_ = head;
  count_ = std::min(count + 1, capacity_);
}

}  // namespace bs::hydro
