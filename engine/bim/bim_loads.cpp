// Loads of the weak-scatterer BIM on the body (eq. 4.16-4.19): memory and impulsive-incident
// pressure, the added mass from the unit impulsive problems, the rotational coupling, the
// incident-field hydrostatic and Froude-Krylov loads, drag and -(dA/dt) nu; and the pressure of
// every wet panel for snapshots.
#include <cmath>
#include <limits>

#include "bim/weak_scatterer.hpp"
#include "hydro/added_mass.hpp"
#include "hydro/drag.hpp"
#include "hydro/froude_krylov.hpp"

namespace bs::bim {

namespace {
// Second-order backward derivative at t2 through (t0, f0), (t1, f1), (t2, f2).
template <class T>
T bdf2_rate(double t0, const T& f0, double t1, const T& f1, double t2, const T& f2) {
  const double h1 = t2 - t1, h2 = t1 - t0;
  return T((2 * h1 + h2) / (h1 * (h1 + h2)) * f2 - (h1 + h2) / (h1 * h2) * f1 +
           h1 / (h2 * (h1 + h2)) * f0);
}
}  // namespace

// The derivative at t of the quadratic through three (time, added mass) points, the last one at t:
// (t, Ab_now_) with the last two accepted steps, or - evaluated at the last accepted step itself
// (the start of a step) - the last three accepted steps.
Mat6 WeakScatterer::added_mass_rate(double t) const {
  const BimMemo& h = hist_;
  if (!opt_.added_mass_rate_current) return (h.A_last - h.A_prev) / (h.t_last - h.t_prev);
  const double tol = 1e-9 * (h.t_last - h.t_prev);
  if (t > h.t_last + tol) return bdf2_rate(h.t_prev, h.A_prev, h.t_last, h.A_last, t, Ab_now_);
  if (h.accepted >= 3 && h.t_prev > h.t_prev2)
    return bdf2_rate(h.t_prev2, h.A_prev2, h.t_prev, h.A_prev, h.t_last, h.A_last);
  return (h.A_last - h.A_prev) / (h.t_last - h.t_prev);
}

bool WeakScatterer::memory_rate_following(int p, double t, double phi, const Vec3& x,
                                          const Vec3& grad, double& rate) const {
  const BimMemo& h = hist_;
  const int f = wet_.face[p];
  // A cut panel's collocation point slides with the waterline and its wet polygon changes
  // shape: its phi_M is not one smooth function along a path; it keeps the boundary problem's.
  if (wet_.cut[p]) return false;
  if (h.accepted < 3 || f >= static_cast<int>(h.phiM_last.size())) return false;
  const double tol = 1e-9 * (h.t_last - h.t_prev);
  double dphi;
  Vec3 dx;
  if (t > h.t_last + tol) {
    if (std::isnan(h.phiM_prev[f]) || std::isnan(h.phiM_last[f])) return false;
    dphi = bdf2_rate(h.t_prev, h.phiM_prev[f], h.t_last, h.phiM_last[f], t, phi);
    dx = bdf2_rate(h.t_prev, h.xc_prev[f], h.t_last, h.xc_last[f], t, x);
  } else {
    // Evaluated at the last accepted step itself: the three accepted steps.
    if (std::isnan(h.phiM_prev2[f]) || std::isnan(h.phiM_prev[f]) || !(h.t_prev > h.t_prev2))
      return false;
    dphi = bdf2_rate(h.t_prev2, h.phiM_prev2[f], h.t_prev, h.phiM_prev[f], h.t_last, phi);
    dx = bdf2_rate(h.t_prev2, h.xc_prev2[f], h.t_prev, h.xc_prev[f], h.t_last, x);
  }
  // d phi/dt following the point = phi_t + x_dot . grad phi.
  rate = dphi - dx.dot(grad);
  return true;
}

// F_k = rho int psi_k D dS, D = -(W x n) . grad phi_M - n . H_M V_p (see BimOptions). With
// V_p = V_n n + V_t, the shape operator S = grad_s n, q0 = n . grad phi0 and the hull condition
// dphi_M/dn = -q0:
//   n . H_M V_t = -(S V_t) . (grad phi0 + grad phi_M) - n . H0 V_t
//   d2phi_M/dn2 = kappa q0 - Lap_s phi_M   (kappa = tr S; Laplace's equation in surface axes)
//   int psi_k V_n Lap_s phi_M dS = -int grad_s(psi_k V_n) . grad_s phi_M dS   (psi_k = 0 at the
//   waterline), grad_s V_n = P_t (n x W + S V_p).
Vec6 WeakScatterer::memory_hull_force(const BodyState& b, const Eval& e, const MatX& gM,
                                      const MatX& psiU) const {
  const MatX sigU = X_.middleCols(2, 6);
  std::array<MatX, 3> gU;
  for (int c = 0; c < 3; ++c) gU[c] = Gb_[c] * sigU;
  Vec6 F = Vec6::Zero();
  for (int p = 0; p < nb_; ++p) {
    const Vec3 n = wet_.geom[p].normal, x = curved_wet_.collocation[p];
    const double Ap = wet_.geom[p].area;
    const Mat3 S = b.R * face_shape_[wet_.face[p]] * b.R.transpose();
    const Mat3 Pt = Mat3::Identity() - n * n.transpose();
    const Vec3 Vp = b.V + b.W.cross(x - b.x);
    const double Vn = Vp.dot(n);
    const Vec3 Vt = Pt * Vp;
    const Vec3 g = gM.row(p).transpose(), v0 = e.wp[p].vel;
    const double q0 = n.dot(v0);
    // psi_k times the pointwise part of D, and the integrated-by-parts part.
    const double point = -b.W.cross(n).dot(g) + (S * Vt).dot(v0 + g) + n.dot(e.wp[p].hess * Vt) -
                         Vn * S.trace() * q0;
    const Vec3 gs_phi = Pt * g, gs_Vn = Pt * (n.cross(b.W) + S * Vp);
    for (int k = 0; k < 6; ++k) {
      const Vec3 gs_psi = Pt * Vec3(gU[0](p, k), gU[1](p, k), gU[2](p, k));
      const double psi = psiU(p, k);
      F(k) += opt_.rho * Ap * (psi * point - (Vn * gs_psi + psi * gs_Vn).dot(gs_phi));
    }
  }
  return F;
}

BimLoads WeakScatterer::body_loads(const BodyState& b, const double* eta, const Eval& e) {
  const double t = b.t, rho = opt_.rho, g = opt_.g;
  const VecX sigM = X_.col(0), sigP = X_.col(1);
  const VecX phiMt = Pb_ * Xt_.col(0);
  MatX gM(nb_, 3), gP(nb_, 3);
  for (int c = 0; c < 3; ++c) {
    gM.col(c) = Gb_[c] * sigM;
    gP.col(c) = Gb_[c] * sigP;
  }
  const MatX psiU = Pb_ * X_.middleCols(2, 6);
  const MatX chi = Pb_ * X_.middleCols(8, 6);
  const VecX psi = Pb_ * sigP;
  const bool following = opt_.memory_rate_following;
  const VecX phiM = following ? VecX(Pb_ * sigM) : VecX();
  t_now_ = t;
  if (hull_ && following) {
    phiM_now_.assign(hull_->faces.size(), std::numeric_limits<double>::quiet_NaN());
    xc_now_.assign(hull_->faces.size(), Vec3::Zero());
    for (int p = 0; p < nb_; ++p) {
      phiM_now_[wet_.face[p]] = phiM(p);
      xc_now_[wet_.face[p]] = curved_wet_.collocation[p];
    }
  }

  hydro::IncidentPressureOptions io;
  io.rho = rho;
  io.g = g;
  io.quadratic = opt_.fk_quadratic;
  io.degree = opt_.quadrature_degree;
  const hydro::IncidentPressure incident(waves_, t, io);
  BimLoads L;
  Vec6 nu6;
  nu6 << b.V, b.W;
  pressure_.assign(nb_, 0.0);
  for (int p = 0; p < nb_; ++p) {
    const double Ap = wet_.geom[p].area;
    const Vec3 c = wet_.geom[p].centroid, n = wet_.geom[p].normal, r = c - b.x;
    const Vec3 v0 = e.wp[p].vel;
    const Vec6& gen = e.gen[p];
    double phit = phiMt(p);
    if (following)
      memory_rate_following(p, t, phiM(p), curved_wet_.collocation[p], gM.row(p).transpose(), phit);
    const double pmem = -rho * (phit + v0.dot(gM.row(p).transpose()));
    const double pii = -rho * v0.dot(gP.row(p).transpose());
    L.memory -= pmem * Ap * gen;
    L.impulsive_incident -= pii * Ap * gen;
    for (int k = 0; k < 6; ++k)
      for (int l = 0; l < 6; ++l) L.added_mass_raw(k, l) -= rho * psiU(p, l) * gen(k) * Ap;
    const double vn = gen.dot(nu6);
    for (int k = 0; k < 6; ++k) L.coupling(k) += rho * chi(p, k) * vn * Ap;
    Vec6 cvec;
    cvec << b.W.cross(n), b.W.cross(r.cross(n)) + b.V.cross(n);
    L.coupling_reciprocal += rho * psi(p) * Ap * cvec;
    const Vec3 Vp = b.V + b.W.cross(curved_wet_.collocation[p] - b.x);
    L.impulsive_convective -= rho * Vp.dot(gP.row(p).transpose()) * Ap * gen;
    pressure_[p] = incident.total(c) + pmem;
    const Vec3 g1 = gM.row(p).transpose() + gP.row(p).transpose();
    L.velocity_squared += 0.5 * rho * g1.squaredNorm() * Ap * gen;
  }
  L.added_mass = 0.5 * (L.added_mass_raw + L.added_mass_raw.transpose());
  if (opt_.impulsive_convective) L.coupling = L.impulsive_convective;
  if (opt_.memory_rate_reciprocal) {
    L.memory_hull = memory_hull_force(b, e, gM, psiU);
    L.memory += L.memory_hull;
  }
  const hydro::PressureLoads pl = hydro::incident_pressure_loads(wet_, waves_, t, b.x, io);
  L.hydrostatic = pl.hydrostatic;
  L.froude_krylov = pl.froude_krylov;
  if (opt_.drag) {
    hydro::DragOptions d;
    d.rho = rho;
    d.cd = opt_.drag_cd;
    d.c_rot = opt_.drag_rot;
    d.model = opt_.drag_model;
    L.drag = hydro::viscous_drag(wet_, b.x, b.V, b.W, &waves_, t, d).wrench;
  }
  Ab_now_ = hydro::to_body_axes(L.added_mass, b.R);
  if (opt_.added_mass_rate && hist_.accepted >= 2 && hist_.t_last > hist_.t_prev) {
    const Mat6 Adot = added_mass_rate(t);
    Vec6 nub;
    nub << b.R.transpose() * b.V, b.R.transpose() * b.W;
    const Vec6 fb = -Adot * nub;
    L.added_mass_rate << b.R * fb.head<3>(), b.R * fb.tail<3>();
  }
  L.waterline_disturbance = waterline_force(b, eta);
  if (opt_.disturbance_quadratic) L.quadratic = L.waterline_disturbance + L.velocity_squared;
  if (opt_.far_field_radius > 0) L.far_field = far_field_force(b, eta);
  L.wetted_area = wet_.area();
  // Displaced volume by the divergence theorem with the lid at z = 0 (exact in calm water).
  for (int p = 0; p < nb_; ++p)
    L.volume += wet_.geom[p].centroid.z() * wet_.geom[p].normal.z() * wet_.geom[p].area;
  return L;
}

}  // namespace bs::bim
