// Weak-scatterer BIM: geometry and mask, the evaluation's stages (right-hand sides, solve,
// free-surface rates, memory-rate problem), accepted steps and the memory. The influence matrix is
// in bim_assembly.cpp, the body loads in bim_loads.cpp. Equations: weak_scatterer.hpp and
// docs/physics.md "Weak-scatterer BIM".
#include "bim/weak_scatterer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "bim/bim_timer.hpp"
#include "bim/blas_threads.hpp"
#include "core/error.hpp"

namespace bs::bim {

WeakScatterer::WeakScatterer(const BimOptions& opt, const Waves& waves, const geom::PanelMesh* hull)
    : opt_(opt),
      waves_(waves),
      grid_(opt.grid),
      solver_(opt.reuse, opt.tol, opt.max_iterations, opt.mixed) {
  quiet_blas_threads();
  hist_ = fresh_memo();
  if (hull) {
    hull_ = std::make_unique<geom::PanelMesh>(*hull);
    for (const Vec3& v : hull_->vertices) hull_reach_ = std::max(hull_reach_, v.head<2>().norm());
    curved_ = hydro::make_curved_hull(*hull_);
    face_shape_ = hydro::face_shape_operators(curved_);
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
      const geom::PanelGeom& g = raw_wet_.geom[p];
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

bool WeakScatterer::assemble_if_moved(const BodyState& b) {
  // Calm water and an unmoved body: the matrix of the last evaluation is still exact.
  const bool same = assembled_ && !waves_.enabled() && b.x == asm_body_.x && b.R == asm_body_.R &&
                    active_ == asm_active_;
  if (!same) {
    assemble();
    assembled_ = true;
    asm_body_ = b;
    asm_active_ = active_;
  }
  return same;
}

// Right-hand sides: 0 memory, 1 impulsive, 2-7 unit impulsive, 8-13 rotational coupling.
void WeakScatterer::right_hand_sides(const BodyState& b, const double* Phi, Eval& e) const {
  const int N = nf_ + nb_;
  e.B = MatX::Zero(N, 14);
  e.gen.resize(nb_);
  e.wp.resize(nb_);
  for (int i = 0; i < nf_; ++i) e.B(i, 0) = Phi[fs_index_[i]];
  for (int p = 0; p < nb_; ++p) {
    const Vec3 c = wet_.geom[p].centroid, n = wet_.geom[p].normal, r = c - b.x;
    const Vec3 rn = r.cross(n);
    e.gen[p] << n, rn;
    e.wp[p] = waves_.at(c, b.t);
    const Vec3 Vp = b.V + b.W.cross(r);
    const int row = nf_ + p;
    e.B(row, 0) = -n.dot(e.wp[p].vel);
    e.B(row, 1) = n.dot(Vp);
    for (int k = 0; k < 6; ++k) e.B(row, 2 + k) = e.gen[p](k);
    const Vec3 c1 = b.W.cross(n), c2 = b.W.cross(rn) + b.V.cross(n);
    for (int k = 0; k < 3; ++k) {
      e.B(row, 8 + k) = c1(k);
      e.B(row, 11 + k) = c2(k);
    }
  }
}

void WeakScatterer::solve(const BodyState& b, const MatX& B, MatX& X, bool unchanged) {
  auto where = [&] {
    return std::to_string(nf_) + " free-surface nodes, " + std::to_string(nb_) +
           " wet panels, body at (" + std::to_string(b.x.x()) + ", " + std::to_string(b.x.y()) +
           ", " + std::to_string(b.x.z()) + ") m";
  };
  // The factorization checks the matrix finite in its copy of it (every solver path that meets
  // a changed matrix ends in one: a NaN residual never passes the reuse solver's tolerance).
  try {
    solver_.solve(A_, B, X, unchanged);
  } catch (const NonFiniteMatrix&) {
    throw ModelError(b.t, "the weak-scatterer influence matrix is not finite (" + where() + ")",
                     "the body or the free surface left the method's range (a diverging run: "
                     "raise solver.steps_per_period; a hull far out of the water: check "
                     "initial.position)");
  } catch (const std::runtime_error& err) {
    throw ModelError(b.t,
                     std::string("the weak-scatterer influence matrix is singular (") + err.what() +
                         "; " + where() + ")",
                     "a source point coincides with a collocation point; raise "
                     "hydro.bim.desing_ld or hydro.bim.waterplane_margin");
  }
}

void WeakScatterer::free_surface_rates(const BodyState& b, const double* eta, const double* Phi,
                                       double* ydot, Eval& e) {
  const double t = b.t, g = opt_.g;
  const int Nn = grid_.size();
  const VecX sigM = X_.col(0), sigP = X_.col(1);
  const VecX phiMz = Gz_ * sigM, psiz = Gz_ * sigP;
  std::vector<Vec2> gPhi, gEta;
  grid_.gradient(Phi, active_, gPhi);
  grid_.gradient(eta, active_, gEta);
  const Vec2 U = b.V.head<2>();
  grid_.advection(eta, active_, U, adv_eta_);
  grid_.advection(Phi, active_, U, adv_phi_);
  lee_inflow(b, sigM, phiMz);
  e.rhs_t = VecX::Zero(nf_ + nb_);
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
    e.rhs_t(i) = phi_t + U.dot(psih) + zdot * psiz(i) - nu * Phi[k];
  }
}

// The radial part of U . grad Phi at the innermost nodes on the lee side (U . e_r < 0: the
// relative flow comes out of the hull, and the grid's upwind difference has no node there and
// gives 0), from the source field: grad_h Phi = grad_h phi_M + grad eta0 phi_M,z (Phi(x, y) =
// phi_M(x, y, eta0)). Without it the lee half of the first ring is held at eta1 = 0, phi_z = 0
// in a steady drift, where the bow ring has its elevation U . grad Phi / g: a spurious
// resistance ~ U^2 (docs/validation.md "Hull pushed through the waves and through calm water").
void WeakScatterer::lee_inflow(const BodyState& b, const VecX& sigM, const VecX& phiMz) {
  if (inner_rows_.empty() || !opt_.lee_inflow) return;
  const Vec2 U = b.V.head<2>();
  const VecX gx = Gx1_ * sigM, gy = Gy1_ * sigM;
  for (int m = 0; m < static_cast<int>(inner_rows_.size()); ++m) {
    const int i = inner_rows_[m], k = fs_index_[i];
    const Vec2 off = grid_.offset(k);
    if (!(off.norm() > 0)) continue;
    const Vec2 er = off.normalized();
    const double ur = U.dot(er);
    if (!(ur < 0)) continue;  // outward relative flow: the grid has the upwind nodes
    const Vec3& x = node_[k];
    const Vec2 ge = waves_.surface(x.x(), x.y(), b.t).grad;
    adv_phi_[k] += ur * er.dot(Vec2(gx(m), gy(m)) + ge * phiMz(i));
  }
}

// Memory-rate problem: body condition d/dt of dphi_M/dn = -dphi0/dn following the panel,
// keeping the incident-field terms (docs/physics.md).
void WeakScatterer::memory_rate(const BodyState& b, Eval& e) {
  for (int p = 0; p < nb_; ++p) {
    const Vec3 c = wet_.geom[p].centroid, n = wet_.geom[p].normal, r = c - b.x;
    const Vec3 Vp = b.V + b.W.cross(r);
    e.rhs_t(nf_ + p) =
        -n.dot(e.wp[p].vel_t) - n.dot(e.wp[p].hess * Vp) - b.W.cross(n).dot(e.wp[p].vel);
  }
  MatX Bt = e.rhs_t;
  solve(b, Bt, Xt_, true);
}

void WeakScatterer::evaluate(const BodyState& b, const double* y, double* ydot, BimLoads* loads) {
  const int Nn = grid_.size();
  const double* eta = y;
  const double* Phi = y + Nn;
  Timer timer;
  geometry(b);
  timings_.geometry += timer.lap();
  const bool same = assemble_if_moved(b);
  timings_.assembly += timer.lap();
  const int N = nf_ + nb_;
  if (N != last_n_) {
    X_.resize(0, 0);
    Xt_.resize(0, 0);
    solver_.reset();
    last_n_ = N;
  }
  Eval e;
  right_hand_sides(b, Phi, e);
  solve(b, e.B, X_, same);
  timings_.solve += timer.lap();
  free_surface_rates(b, eta, Phi, ydot, e);
  timings_.free_surface += timer.lap();
  if (nb_ == 0) {
    if (loads) *loads = BimLoads{};
    pressure_.clear();
    ++timings_.evaluations;
    return;
  }
  memory_rate(b, e);
  timings_.solve += timer.lap();
  const BimLoads L = body_loads(b, eta, e);
  if (loads) *loads = L;
  timings_.loads += timer.lap();
  ++timings_.evaluations;
}

// A disturbance elevation of twice the hull's horizontal reach is no weak scatterer: stop with the
// facts instead of running on into a singular matrix (docs/validation.md, Case I).
void WeakScatterer::check_disturbance(const BodyState& b, const double* y) const {
  const int Nn = grid_.size();
  int worst = -1;
  for (int k = 0; k < Nn; ++k)
    if (active_[k] && (worst < 0 || std::abs(y[k]) > std::abs(y[worst]))) worst = k;
  if (worst < 0 || std::abs(y[worst]) <= 2 * hull_reach_) return;
  const double r = grid_.offset(worst).norm();
  const double tilt = std::acos(std::clamp(b.R(2, 2), -1.0, 1.0)) * 180 / kPi;
  throw ModelError(
      "weak-scatterer BIM broke down at t = " + std::to_string(b.t) +
      " s: free-surface disturbance " + std::to_string(y[worst]) + " m at " + std::to_string(r) +
      " m from the body axis (limit 2 x hull reach = " + std::to_string(2 * hull_reach_) +
      " m), body tilt " + std::to_string(tilt) + " deg, horizontal speed " +
      std::to_string(b.V.head<2>().norm()) +
      " m/s; the innermost free-surface nodes next to a strongly tilted hull are unstable "
      "(docs/validation.md, coupled Case I)");
}

// Nodes that became active (wet) take the average of their previously active neighbours.
void WeakScatterer::seed_new_nodes(const std::vector<char>& old, double* y) const {
  const int Nn = grid_.size(), nx = grid_.nx(), ny = grid_.ny();
  const bool polar = grid_.kind() == GridKind::Polar;
  for (int k = 0; k < Nn; ++k) {
    if (!active_[k] || old[k]) continue;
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

void WeakScatterer::accept(const BodyState& b, double* y) {
  const double dt = hist_.accepted > 0 ? b.t - hist_.t_accepted : 0.0;
  hist_.t_accepted = b.t;
  // The history holds the evaluations' own values at their own times: in Simulation the last
  // evaluation before an accepted step is at its end (b.t); a forced run's Adams-Bashforth step
  // evaluates only at the step's start, so its history runs one step behind, correctly dated.
  const double te = t_now_;
  if (hist_.accepted == 0 || te > hist_.t_last) {
    hist_.A_prev2 = hist_.A_prev;
    hist_.t_prev2 = hist_.t_prev;
    hist_.A_prev = hist_.A_last;
    hist_.t_prev = hist_.t_last;
    hist_.A_last = Ab_now_;
    hist_.t_last = te;
    ++hist_.accepted;
    hist_.phiM_prev2 = std::move(hist_.phiM_prev);
    hist_.phiM_prev = std::move(hist_.phiM_last);
    hist_.phiM_last = phiM_now_;
    hist_.xc_prev2 = std::move(hist_.xc_prev);
    hist_.xc_prev = std::move(hist_.xc_last);
    hist_.xc_last = xc_now_;
  }
  // The control circle drifts with the body's low-passed velocity (first-order filter).
  const double tau = opt_.far_field_lag * 2 * kPi / std::sqrt(opt_.g * opt_.k_ref);
  hist_.circle_centre += dt * hist_.circle_velocity;
  hist_.circle_velocity += std::min(1.0, dt / tau) * (b.V.head<2>() - hist_.circle_velocity);
  if (!hull_) return;
  check_disturbance(b, y);
  const std::vector<char> old = active_;
  update_mask(b);
  seed_new_nodes(old, y);
}

BimMemo WeakScatterer::fresh_memo() const {
  BimMemo m;
  m.circle_centre = opt_.far_field_centre;
  return m;
}

BimMemo WeakScatterer::memo() const {
  BimMemo m = hist_;
  if (solver_.reuses()) {
    m.solver = solver_.memory();
    m.X = X_;
    m.Xt = Xt_;
    m.last_n = last_n_;
    m.assembled = assembled_ && !waves_.enabled();
    m.assembled_at = asm_body_;
    m.assembled_mask = asm_active_;
  }
  return m;
}

void WeakScatterer::restore(const BodyState& b, const BimMemo* m) {
  hist_ = m ? *m : fresh_memo();
  Ab_now_ = hist_.A_last;
  t_now_ = hist_.t_last;
  phiM_now_ = hist_.phiM_last;
  xc_now_ = hist_.xc_last;
  solver_.reset();
  X_.resize(0, 0);
  Xt_.resize(0, 0);
  last_n_ = -1;
  assembled_ = false;
  if (m && solver_.reuses()) {
    // The matrix of the last assembly (rebuilt: assembly is deterministic), its factorization
    // and the warm starts, so the next solve takes the same path as in the original run.
    if (m->assembled) {
      active_ = m->assembled_mask;
      geometry(m->assembled_at);
      assemble();
      assembled_ = true;
      asm_body_ = m->assembled_at;
      asm_active_ = m->assembled_mask;
    }
    solver_.restore(m->solver);
    X_ = m->X;
    Xt_ = m->Xt;
    last_n_ = m->last_n;
  }
  update_mask(b);
}

}  // namespace bs::bim
