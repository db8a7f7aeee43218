// Body-exact hydrostatic and Froude-Krylov pressure integration; see froude_krylov.hpp.
#include "hydro/froude_krylov.hpp"

namespace bs::hydro {

IncidentPressure::IncidentPressure(const Waves& waves, double t, const IncidentPressureOptions& opt)
    : rho_(opt.rho),
      g_(opt.g),
      on_(waves.enabled() && waves.ramp(t) > 0),
      quadratic_(opt.quadratic),
      deep_(waves.deep()),
      k_(waves.k()),
      w_(waves.omega()),
      h_(waves.depth()),
      t_(t),
      c0_(0.0),
      r_(waves.ramp(t)),
      rd_(waves.ramp_dot(t)),
      den_(1.0),
      dir_(waves.direction()) {
  if (!on_) return;
  const auto& cs = waves.components();
  if (cs.size() == 1) {  // the regular wave's arithmetic
    k_ = cs[0].k;
    w_ = cs[0].omega;
    dir_ = cs[0].dir;
    ph_ = cs[0].phase;
    c0_ = waves.gravity() * cs[0].amplitude / w_;
    den_ = deep_ ? 1.0 : 1 + std::exp(-2 * k_ * h_);
    return;
  }
  for (const auto& c : cs)
    comps_.push_back({c.k * c.dir.x(), c.k * c.dir.y(), c.k, c.omega * t - c.phase,
                      waves.gravity() * c.amplitude / c.omega, c.omega,
                      deep_ ? 1.0 : 1 + std::exp(-2 * c.k * h_)});
}

double IncidentPressure::froude_krylov(const Vec3& x) const {
  if (!on_) return 0.0;
  if (!comps_.empty()) return froude_krylov_sum(x);
  double th = k_ * (dir_.x() * x.x() + dir_.y() * x.y()) - w_ * t_;
  if (ph_ != 0) th += ph_;
  const double sn = std::sin(th), cs = std::cos(th);
  double Z, Zp;
  if (deep_) {
    Z = std::exp(k_ * x.z());
    Zp = k_ * Z;
  } else {
    const double e1 = std::exp(k_ * x.z()), e2 = std::exp(-k_ * (x.z() + 2 * h_));
    Z = (e1 + e2) / den_;
    Zp = k_ * (e1 - e2) / den_;
  }
  const double phi_t = c0_ * Z * (rd_ * sn - w_ * r_ * cs);
  double p = -rho_ * phi_t;
  if (quadratic_) {
    const double u = c0_ * r_ * Z * k_ * cs, wz = c0_ * r_ * Zp * sn;
    p -= 0.5 * rho_ * (u * u + wz * wz);
  }
  return p;
}

double IncidentPressure::froude_krylov_sum(const Vec3& x) const {
  double phi_t = 0, ux = 0, uy = 0, wz = 0;
  for (const Comp& c : comps_) {
    const double th = c.kx * x.x() + c.ky * x.y() - c.wt;
    const double sn = std::sin(th), cs = std::cos(th);
    double Z, Zp;
    if (deep_) {
      Z = std::exp(c.k * x.z());
      Zp = c.k * Z;
    } else {
      const double e1 = std::exp(c.k * x.z()), e2 = std::exp(-c.k * (x.z() + 2 * h_));
      Z = (e1 + e2) / c.den;
      Zp = c.k * (e1 - e2) / c.den;
    }
    phi_t += c.c0 * Z * (rd_ * sn - c.w * r_ * cs);
    const double a = c.c0 * r_ * Z * cs;
    ux += a * c.kx;
    uy += a * c.ky;
    wz += c.c0 * r_ * Zp * sn;
  }
  double p = -rho_ * phi_t;
  if (quadratic_) p -= 0.5 * rho_ * (ux * ux + uy * uy + wz * wz);
  return p;
}

void wetted_panels(const WetSurface& wet, const Waves& waves, double t,
                   const IncidentPressureOptions& opt, FrameSnapshot& snap) {
  const IncidentPressure pressure(waves, t, opt);
  snap.wetted.clear();
  for (int k = 0; k < wet.count(); ++k) {
    WettedPanel p;
    p.polygon = wet.polygon(k);
    p.pressure = pressure.total(wet.geom[k].centroid);
    snap.wetted.push_back(std::move(p));
  }
}

PressureLoads incident_pressure_loads(const WetSurface& wet, const Waves& waves, double t,
                                      const Vec3& origin, const IncidentPressureOptions& opt) {
  PressureLoads L;
  std::vector<geom::QuadPoint> q;
  const IncidentPressure P(waves, t, opt);
  const bool waves_on = waves.enabled() && waves.ramp(t) > 0;
  for (int kk = 0; kk < wet.count(); ++kk) {
    const Vec3& n = wet.geom[kk].normal;
    q.clear();
    geom::polygon_quadrature(wet.poly(kk), wet.size(kk), n, opt.degree, q);
    Vec3 fh = Vec3::Zero(), mh = Vec3::Zero(), ff = Vec3::Zero(), mf = Vec3::Zero();
    for (const auto& qp : q) {
      const Vec3 d = qp.x - origin;
      const double phs = P.hydrostatic(qp.x) * qp.w;
      fh += phs * Vec3::Ones();
      mh += phs * d;
      if (!waves_on) continue;
      const double pfk = P.froude_krylov(qp.x) * qp.w;
      ff += pfk * Vec3::Ones();
      mf += pfk * d;
    }
    // Force -sum p n w; moment -sum p (d x n) w = -(sum p d w) x n.
    L.hydrostatic.head<3>() -= fh.x() * n;
    L.hydrostatic.tail<3>() -= mh.cross(n);
    L.froude_krylov.head<3>() -= ff.x() * n;
    L.froude_krylov.tail<3>() -= mf.cross(n);
  }
  return L;
}

Vec6 integrate_pressure(const WetSurface& wet, const std::function<double(const Vec3&)>& p,
                        const Vec3& origin, int degree) {
  Vec6 F = Vec6::Zero();
  std::vector<geom::QuadPoint> q;
  for (int k = 0; k < wet.count(); ++k) {
    const Vec3& n = wet.geom[k].normal;
    q.clear();
    geom::polygon_quadrature(wet.poly(k), wet.size(k), n, degree, q);
    for (const auto& qp : q) {
      double pw = p(qp.x) * qp.w;
      F.head<3>() -= pw * n;
      F.tail<3>() -= pw * (qp.x - origin).cross(n);
    }
  }
  return F;
}

}  // namespace bs::hydro
