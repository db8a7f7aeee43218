// Weak-scatterer BIM: geometry, influence matrix, the fourteen (+1) problems, free-surface rates
// and loads. Equations: weak_scatterer.hpp and docs/physics.md "Weak-scatterer BIM".
#include "bim/weak_scatterer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "hydro/added_mass.hpp"
#include "hydro/drag.hpp"
#include "hydro/froude_krylov.hpp"
#include "hydro/hess_smith.hpp"

namespace bs::bim {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

WeakScatterer::WeakScatterer(const BimOptions& opt, const Waves& waves,
                             const hydro::PanelMesh* hull)
    : opt_(opt), waves_(waves), grid_(opt.grid), solver_(opt.reuse, opt.tol, opt.max_iterations) {
  if (hull) {
    hull_ = std::make_unique<hydro::PanelMesh>(*hull);
    for (const Vec3& v : hull_->vertices) hull_reach_ = std::max(hull_reach_, v.head<2>().norm());
    curved_ = hydro::make_curved_hull(*hull_);
  }
  active_.assign(grid_.size(), 1);
  node_.assign(grid_.size(), Vec3::Zero());
  source_.assign(grid_.size(), Vec3::Zero());
}

double WeakScatterer::max_time_step() const {
  return kStabilityFactor / std::sqrt(opt_.g * kPi / grid_.min_spacing());
}

void WeakScatterer::geometry(const BodyState& b) {
  const double t = b.t;
  wet_.clear();
  nb_ = 0;
  if (hull_) {
    hydro::transform_points(hull_->vertices, b.R, b.x, hull_pts_);
    hydro::clip_mesh(hull_pts_, hull_->faces, hydro::WaveLevel(waves_, t), raw_wet_);
    // Keep well-formed polygons only (a vanishing cut sliver has no usable normal).
    wet_.clear();
    wet_.waterline = raw_wet_.waterline;
    for (int p = 0; p < raw_wet_.count(); ++p) {
      const hydro::PanelGeom& g = raw_wet_.geom[p];
      if (!(g.area > 1e-10 * g.diameter * g.diameter) || !g.normal.allFinite() ||
          !g.centroid.allFinite())
        continue;
      const Vec3* v = raw_wet_.poly(p);
      wet_.points.insert(wet_.points.end(), v, v + raw_wet_.size(p));
      wet_.start.push_back(static_cast<int>(wet_.points.size()));
      wet_.face.push_back(raw_wet_.face[p]);
      wet_.geom.push_back(g);
      wet_.cut.push_back(raw_wet_.cut[p]);
    }
    nb_ = wet_.count();
    curved_wet_.build(wet_, curved_, b.R, b.x);
  }
  const Vec2 c = b.x.head<2>();
  for (int k = 0; k < grid_.size(); ++k) {
    const Vec2 p = c + grid_.offset(k);
    node_[k] = Vec3(p.x(), p.y(), waves_.elevation(p.x(), p.y(), t));
    source_[k] = node_[k] + Vec3(0, 0, grid_.desing(k));
  }
  fs_index_.clear();
  for (int k = 0; k < grid_.size(); ++k)
    if (active_[k]) fs_index_.push_back(k);
  nf_ = static_cast<int>(fs_index_.size());
}

void WeakScatterer::update_mask(const BodyState& b) {
  geometry(b);
  if (!hull_ || nb_ == 0) {
    active_.assign(grid_.size(), 1);
  } else {
    std::vector<std::array<Vec3, 2>> wl = wet_.waterline;
    if (wl.empty()) {
      // Waterline exactly on panel edges: take the wet edges lying on the surface.
      hydro::WaveLevel lev(waves_, b.t);
      const double eps = 1e-9 * std::max(1.0, b.x.norm());
      for (int p = 0; p < wet_.count(); ++p) {
        const Vec3* v = wet_.poly(p);
        const int n = wet_.size(p);
        for (int e = 0; e < n; ++e) {
          const Vec3 &a = v[e], &c = v[(e + 1) % n];
          if (std::abs(lev(a)) < eps && std::abs(lev(c)) < eps) wl.push_back({a, c});
        }
      }
    }
    // Wet panels facing upwards have fluid above them (a hull leaning out under the surface, a
    // submerged deck): no free-surface node may sit over them, or the node and the panel nearly
    // coincide (ill-conditioned, and the fluid there is not a free surface over deep water).
    std::vector<std::vector<Vec2>> covers;
    for (int p = 0; p < wet_.count(); ++p) {
      if (!(wet_.geom[p].normal.z() > 1e-3)) continue;
      std::vector<Vec2> c;
      const Vec3* v = wet_.poly(p);
      for (int e = 0; e < wet_.size(p); ++e) c.push_back(v[e].head<2>());
      covers.push_back(std::move(c));
    }
    grid_.mask(b.x.head<2>(), wl, opt_.waterplane_margin, active_, &covers);
  }
  geometry(b);
}

void WeakScatterer::assemble() {
  const int N = nf_ + nb_;
  A_.resize(N, N);
  Gz_.resize(nf_, N);
  Pb_.resize(nb_, N);
  for (auto& G : Gb_) G.resize(nb_, N);
  // Free-surface point sources.
  for (int j = 0; j < nf_; ++j) {
    const Vec3 xi = source_[fs_index_[j]];
    for (int i = 0; i < nf_; ++i) {
      const Vec3 d = node_[fs_index_[i]] - xi;
      const double r2 = d.squaredNorm(), r = std::sqrt(r2);
      A_(i, j) = 1.0 / r;
      Gz_(i, j) = -d.z() / (r2 * r);
    }
    for (int p = 0; p < nb_; ++p) {
      const hydro::Influence f = hydro::point_source(xi, curved_wet_.collocation[p]);
      A_(nf_ + p, j) = f.grad.dot(wet_.geom[p].normal);
      Pb_(p, j) = f.phi;
      for (int c = 0; c < 3; ++c) Gb_[c](p, j) = f.grad(c);
    }
  }
  // Body source panels.
  for (int q = 0; q < nb_; ++q) {
    const Vec3* v = wet_.poly(q);
    const int nv = wet_.size(q);
    const hydro::PanelGeom& g = wet_.geom[q];
    const int col = nf_ + q;
    for (int i = 0; i < nf_; ++i) {
      const Vec3& x = node_[fs_index_[i]];
      const hydro::Influence f = hydro::source_panel(v, nv, g, x, opt_.far_factor);
      const hydro::Influence c = curved_wet_.bulge(q, wet_, x, opt_.far_factor);
      A_(i, col) = f.phi + c.phi;
      Gz_(i, col) = f.grad.z() + c.grad.z();
    }
    for (int p = 0; p < nb_; ++p) {
      const hydro::PanelGeom& gp = wet_.geom[p];
      hydro::Influence f;
      if (p == q) {
        f = hydro::source_panel_exact(v, nv, g, gp.centroid);
        // On the fluid (+n) side: normal part -2 pi, in-plane part as computed.
        // Curvature term of the true curved patch (as in hydro/added_mass.hpp).
        const double dn = -2 * kPi - 0.5 * curved_wet_.curvature[p] * f.phi;
        f.grad = f.grad - f.grad.dot(gp.normal) * gp.normal + dn * gp.normal;
      } else {
        // Flat panel + its bulge to the smooth hull, at the lifted collocation point.
        const Vec3& x = curved_wet_.collocation[p];
        f = hydro::source_panel(v, nv, g, x, opt_.far_factor);
        const hydro::Influence c = curved_wet_.bulge(q, wet_, x, opt_.far_factor);
        f.phi += c.phi;
        f.grad += c.grad;
      }
      A_(nf_ + p, col) = f.grad.dot(gp.normal);
      Pb_(p, col) = f.phi;
      for (int c = 0; c < 3; ++c) Gb_[c](p, col) = f.grad(c);
    }
  }
}

void WeakScatterer::evaluate(const BodyState& b, const double* y, double* ydot, BimLoads* loads) {
  auto t0 = Clock::now();
  const double t = b.t, rho = opt_.rho, g = opt_.g;
  const int Nn = grid_.size();
  const double* eta = y;
  const double* Phi = y + Nn;
  geometry(b);
  timings_.geometry += seconds_since(t0);
  t0 = Clock::now();
  // Calm water and an unmoved body: the matrix of the last evaluation is still exact.
  const bool same =
      assembled_ && !waves_.enabled() && b.x == asm_x_ && b.R == asm_R_ && active_ == asm_active_;
  if (!same) {
    assemble();
    assembled_ = true;
    asm_x_ = b.x;
    asm_R_ = b.R;
    asm_active_ = active_;
  }
  timings_.assembly += seconds_since(t0);
  t0 = Clock::now();
  const int N = nf_ + nb_;
  if (N != last_n_) {
    X_.resize(0, 0);
    Xt_.resize(0, 0);
    solver_.reset();
    last_n_ = N;
  }

  // Right-hand sides: 0 memory, 1 impulsive, 2-7 unit impulsive, 8-13 rotational coupling.
  MatX B = MatX::Zero(N, 14);
  std::vector<Vec6> gen(nb_);
  std::vector<WavePoint> wp(nb_);
  for (int i = 0; i < nf_; ++i) B(i, 0) = Phi[fs_index_[i]];
  for (int p = 0; p < nb_; ++p) {
    const Vec3 c = wet_.geom[p].centroid, n = wet_.geom[p].normal, r = c - b.x;
    const Vec3 rn = r.cross(n);
    gen[p] << n, rn;
    wp[p] = waves_.at(c, t);
    const Vec3 Vp = b.V + b.W.cross(r);
    const int row = nf_ + p;
    B(row, 0) = -n.dot(wp[p].vel);
    B(row, 1) = n.dot(Vp);
    for (int k = 0; k < 6; ++k) B(row, 2 + k) = gen[p](k);
    const Vec3 c1 = b.W.cross(n), c2 = b.W.cross(rn) + b.V.cross(n);
    for (int k = 0; k < 3; ++k) {
      B(row, 8 + k) = c1(k);
      B(row, 11 + k) = c2(k);
    }
  }
  if (!same && !A_.allFinite())
    throw std::runtime_error(
        "weak-scatterer BIM: non-finite influence matrix at t = " + std::to_string(t) + " (" +
        std::to_string(nf_) + " nodes, " + std::to_string(nb_) + " wet panels)");
  try {
    solver_.solve(A_, B, X_, same);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) +
                             " in the weak-scatterer BIM at t = " + std::to_string(t) + " (" +
                             std::to_string(nf_) + " nodes, " + std::to_string(nb_) +
                             " wet panels, body at " + std::to_string(b.x.x()) + ", " +
                             std::to_string(b.x.y()) + ", " + std::to_string(b.x.z()) + ")");
  }
  timings_.solve += seconds_since(t0);
  t0 = Clock::now();

  // Free-surface rates.
  VecX sigM = X_.col(0), sigP = X_.col(1);
  VecX phiMz = Gz_ * sigM, psiz = Gz_ * sigP;
  std::vector<Vec2> gPhi, gEta;
  grid_.gradient(Phi, active_, gPhi);
  grid_.gradient(eta, active_, gEta);
  const Vec2 U = b.V.head<2>();
  grid_.advection(eta, active_, U, adv_eta_);
  grid_.advection(Phi, active_, U, adv_phi_);
  VecX rhs_t = VecX::Zero(N);
  for (int k = 0; k < Nn; ++k) {
    ydot[k] = 0;
    ydot[Nn + k] = 0;
  }
  for (int i = 0; i < nf_; ++i) {
    const int k = fs_index_[i];
    const Vec3& x = node_[k];
    const WaveSurface s = waves_.surface(x.x(), x.y(), t);
    const Vec2 ge = s.grad;
    const Vec2 phiMh = gPhi[k] - ge * phiMz(i);
    const Vec2 psih = -ge * psiz(i);
    Vec3 grad1;
    grad1 << phiMh + psih, phiMz(i) + psiz(i);
    const double e1 = eta[k];
    double eta_t, phi_t;
    if (opt_.incident_terms && waves_.enabled()) {
      const WavePoint w = waves_.at(x, t);
      const Vec3 h3 = w.hess.col(2);
      eta_t = grad1.z() + w.phi_zz * e1 - w.vel.head<2>().dot(gEta[k]) - grad1.head<2>().dot(ge) -
              h3.head<2>().dot(ge) * e1;
      phi_t = -g * e1 - w.vel.dot(grad1) - e1 * (w.vel_t.z() + w.vel.dot(h3));
    } else {
      eta_t = grad1.z();
      phi_t = -g * e1;
    }
    const double zdot = s.eta_t + U.dot(ge);
    const double nu = grid_.damping(k);
    // Rates following the node (it moves with U): d/dt = d/dt|x + U . grad; for Phi(x, t) =
    // phi1(x, eta0(x, t), t): U . grad Phi + eta0_t phi1_z (= U . grad1_h + zdot grad1_z).
    ydot[k] = eta_t + adv_eta_[k] - nu * e1;
    ydot[Nn + k] = phi_t + adv_phi_[k] + s.eta_t * grad1.z() - nu * Phi[k];
    // d phi_M / dt at the (fixed) node position: phi_t + U . psi_h + zdot psi_z (the same as the
    // node rate minus U . grad_h phi_M and zdot phi_M,z, without the grid's differences).
    rhs_t(i) = phi_t + U.dot(psih) + zdot * psiz(i) - nu * Phi[k];
  }
  timings_.free_surface += seconds_since(t0);
  if (nb_ == 0) {
    if (loads) *loads = BimLoads{};
    pressure_.clear();
    ++timings_.evaluations;
    return;
  }

  // Memory-rate problem: body condition d/dt of dphi_M/dn = -dphi0/dn following the panel,
  // keeping the incident-field terms (docs/physics.md).
  t0 = Clock::now();
  for (int p = 0; p < nb_; ++p) {
    const Vec3 c = wet_.geom[p].centroid, n = wet_.geom[p].normal, r = c - b.x;
    const Vec3 Vp = b.V + b.W.cross(r);
    rhs_t(nf_ + p) = -n.dot(wp[p].vel_t) - n.dot(wp[p].hess * Vp) - b.W.cross(n).dot(wp[p].vel);
  }
  MatX Bt = rhs_t;
  solver_.solve(A_, Bt, Xt_, true);
  timings_.solve += seconds_since(t0);
  t0 = Clock::now();

  // Body fields.
  VecX phiMt = Pb_ * Xt_.col(0);
  MatX gM(nb_, 3), gP(nb_, 3);
  for (int c = 0; c < 3; ++c) {
    gM.col(c) = Gb_[c] * sigM;
    gP.col(c) = Gb_[c] * sigP;
  }
  MatX psiU = Pb_ * X_.middleCols(2, 6);
  MatX chi = Pb_ * X_.middleCols(8, 6);
  VecX psi = Pb_ * sigP;

  BimLoads L;
  Vec6 nu6;
  nu6 << b.V, b.W;
  pressure_.assign(nb_, 0.0);
  for (int p = 0; p < nb_; ++p) {
    const double Ap = wet_.geom[p].area;
    const Vec3 c = wet_.geom[p].centroid, n = wet_.geom[p].normal, r = c - b.x;
    const Vec3 v0 = wp[p].vel;
    const double pmem = -rho * (phiMt(p) + v0.dot(gM.row(p).transpose()));
    const double pii = -rho * v0.dot(gP.row(p).transpose());
    L.memory -= pmem * Ap * gen[p];
    L.impulsive_incident -= pii * Ap * gen[p];
    for (int k = 0; k < 6; ++k)
      for (int l = 0; l < 6; ++l) L.added_mass_raw(k, l) -= rho * psiU(p, l) * gen[p](k) * Ap;
    const double vn = gen[p].dot(nu6);
    for (int k = 0; k < 6; ++k) L.coupling(k) += rho * chi(p, k) * vn * Ap;
    Vec6 cvec;
    cvec << b.W.cross(n), b.W.cross(r.cross(n)) + b.V.cross(n);
    L.coupling_reciprocal += rho * psi(p) * Ap * cvec;
    double pfk = -rho * wp[p].phi_t;
    if (opt_.fk_quadratic) pfk -= 0.5 * rho * v0.squaredNorm();
    pressure_[p] = -rho * g * c.z() + pfk + pmem;
  }
  L.added_mass = 0.5 * (L.added_mass_raw + L.added_mass_raw.transpose());
  hydro::IncidentPressureOptions io;
  io.rho = rho;
  io.g = g;
  io.quadratic = opt_.fk_quadratic;
  io.degree = opt_.quadrature_degree;
  const hydro::PressureLoads pl = hydro::incident_pressure_loads(wet_, waves_, t, b.x, io);
  L.hydrostatic = pl.hydrostatic;
  L.froude_krylov = pl.froude_krylov;
  if (opt_.drag) {
    hydro::DragOptions d;
    d.rho = rho;
    d.cd = opt_.drag_cd;
    d.c_rot = opt_.drag_rot;
    L.drag = hydro::viscous_drag(wet_, b.x, b.V, b.W, &waves_, t, d).wrench;
  }
  Ab_now_ = hydro::to_body_axes(L.added_mass, b.R);
  if (opt_.added_mass_rate && accepted_ >= 2 && t_last_ > t_prev_) {
    const Mat6 Adot = (Ab_last_ - Ab_prev_) / (t_last_ - t_prev_);
    Vec6 nub;
    nub << b.R.transpose() * b.V, b.R.transpose() * b.W;
    const Vec6 fb = -Adot * nub;
    L.added_mass_rate << b.R * fb.head<3>(), b.R * fb.tail<3>();
  }
  L.wetted_area = wet_.area();
  for (int p = 0; p < nb_; ++p)
    L.volume += wet_.geom[p].centroid.z() * wet_.geom[p].normal.z() * wet_.geom[p].area;
  // (divergence theorem with the lid at z = 0: exact in calm water)
  if (loads) *loads = L;
  timings_.loads += seconds_since(t0);
  ++timings_.evaluations;
}

void WeakScatterer::accept(const BodyState& b, double* y) {
  Ab_prev_ = Ab_last_;
  t_prev_ = t_last_;
  Ab_last_ = Ab_now_;
  t_last_ = b.t;
  ++accepted_;
  if (!hull_) return;
  // A disturbance elevation of twice the hull's horizontal reach is no weak scatterer: stop
  // with the facts instead of running on into a singular matrix (docs/validation.md, Case I).
  {
    const int Nn = grid_.size();
    int worst = -1;
    for (int k = 0; k < Nn; ++k)
      if (active_[k] && (worst < 0 || std::abs(y[k]) > std::abs(y[worst]))) worst = k;
    if (worst >= 0 && !(std::abs(y[worst]) <= 2 * hull_reach_)) {
      const double r = grid_.offset(worst).norm();
      const double tilt = std::acos(std::clamp(b.R(2, 2), -1.0, 1.0)) * 180 / kPi;
      throw ModelError(
          "weak-scatterer BIM broke down at t = " + std::to_string(b.t) +
          " s: free-surface disturbance " + std::to_string(y[worst]) + " m at " +
          std::to_string(r) + " m from the body axis (limit 2 x hull reach = " +
          std::to_string(2 * hull_reach_) + " m), body tilt " + std::to_string(tilt) +
          " deg, horizontal speed " + std::to_string(b.V.head<2>().norm()) +
          " m/s; the innermost free-surface nodes next to a strongly tilted hull are unstable "
          "(docs/validation.md, coupled Case I)");
    }
  }
  const std::vector<char> old = active_;
  update_mask(b);
  const int Nn = grid_.size(), nx = grid_.nx(), ny = grid_.ny();
  const bool polar = grid_.kind() == GridKind::Polar;
  for (int k = 0; k < Nn; ++k) {
    if (!active_[k] || old[k]) continue;
    // Newly wet node: average of its previously active neighbours (zero when none).
    double se = 0, sp = 0;
    int cnt = 0;
    const int i = grid_.ix(k), j = grid_.iy(k);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int ii = i + di;
        int jj = j + dj;
        if (polar) jj = (jj + ny) % ny;
        if ((di == 0 && dj == 0) || ii < 0 || jj < 0 || ii >= nx || jj >= ny) continue;
        const int m = grid_.index(ii, jj);
        if (old[m] && active_[m]) {
          se += y[m];
          sp += y[Nn + m];
          ++cnt;
        }
      }
    y[k] = cnt ? se / cnt : 0.0;
    y[Nn + k] = cnt ? sp / cnt : 0.0;
  }
}

}  // namespace bs::bim
