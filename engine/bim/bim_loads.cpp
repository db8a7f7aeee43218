// Loads of the weak-scatterer BIM on the body (eq. 4.16-4.19): memory and impulsive-incident
// pressure, the added mass from the unit impulsive problems, the rotational coupling, the
// incident-field hydrostatic and Froude-Krylov loads, drag and -(dA/dt) nu; and the pressure of
// every wet panel for snapshots.
#include "bim/weak_scatterer.hpp"
#include "hydro/added_mass.hpp"
#include "hydro/drag.hpp"
#include "hydro/froude_krylov.hpp"

namespace bs::bim {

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
    const double pmem = -rho * (phiMt(p) + v0.dot(gM.row(p).transpose()));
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
    pressure_[p] = incident.total(c) + pmem;
    const Vec3 g1 = gM.row(p).transpose() + gP.row(p).transpose();
    L.velocity_squared += 0.5 * rho * g1.squaredNorm() * Ap * n;
  }
  L.added_mass = 0.5 * (L.added_mass_raw + L.added_mass_raw.transpose());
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
    const Mat6 Adot = (hist_.A_last - hist_.A_prev) / (hist_.t_last - hist_.t_prev);
    Vec6 nub;
    nub << b.R.transpose() * b.V, b.R.transpose() * b.W;
    const Vec6 fb = -Adot * nub;
    L.added_mass_rate << b.R * fb.head<3>(), b.R * fb.tail<3>();
  }
  L.waterline_disturbance = waterline_force(b, eta);
  if (opt_.far_field_radius > 0) L.far_field = far_field_force(b, eta);
  L.wetted_area = wet_.area();
  // Displaced volume by the divergence theorem with the lid at z = 0 (exact in calm water).
  for (int p = 0; p < nb_; ++p)
    L.volume += wet_.geom[p].centroid.z() * wet_.geom[p].normal.z() * wet_.geom[p].area;
  return L;
}

}  // namespace bs::bim
