// Body-exact hydrostatic and Froude-Krylov pressure integration; see froude_krylov.hpp.
#include "hydro/froude_krylov.hpp"

namespace bs::hydro {

PressureLoads incident_pressure_loads(const WetSurface& wet, const Waves& waves, double t,
                                      const Vec3& origin, const IncidentPressureOptions& opt) {
  PressureLoads L;
  std::vector<QuadPoint> q;
  const bool waves_on = waves.enabled() && waves.ramp(t) > 0;
  // Incident field terms that do not depend on the point (Waves::at, specialised: only phi_t and
  // |grad phi0|^2 are needed; the test compares with Waves::at).
  const double k = waves.k(), w = waves.omega(), h = waves.depth();
  const double c0 = waves_on ? waves.gravity() * waves.amplitude() / w : 0.0;
  const double r = waves.ramp(t), rd = waves.ramp_dot(t);
  const Vec2 dir = waves.direction();
  const bool deep = waves.deep();
  const double den = deep ? 1.0 : 1 + std::exp(-2 * k * h);
  for (int kk = 0; kk < wet.count(); ++kk) {
    const Vec3& n = wet.geom[kk].normal;
    q.clear();
    polygon_quadrature(wet.poly(kk), wet.size(kk), n, opt.degree, q);
    Vec3 fh = Vec3::Zero(), mh = Vec3::Zero(), ff = Vec3::Zero(), mf = Vec3::Zero();
    for (const auto& qp : q) {
      const Vec3 d = qp.x - origin;
      const double phs = -opt.rho * opt.g * qp.x.z() * qp.w;
      fh += phs * Vec3::Ones();
      mh += phs * d;
      if (!waves_on) continue;
      const double th = k * (dir.x() * qp.x.x() + dir.y() * qp.x.y()) - w * t;
      const double sn = std::sin(th), cs = std::cos(th);
      double Z, Zp;
      if (deep) {
        Z = std::exp(k * qp.x.z());
        Zp = k * Z;
      } else {
        const double e1 = std::exp(k * qp.x.z()), e2 = std::exp(-k * (qp.x.z() + 2 * h));
        Z = (e1 + e2) / den;
        Zp = k * (e1 - e2) / den;
      }
      const double phi_t = c0 * Z * (rd * sn - w * r * cs);
      double pfk = -opt.rho * phi_t;
      if (opt.quadratic) {
        const double u = c0 * r * Z * k * cs, wz = c0 * r * Zp * sn;
        pfk -= 0.5 * opt.rho * (u * u + wz * wz);
      }
      pfk *= qp.w;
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
  std::vector<QuadPoint> q;
  for (int k = 0; k < wet.count(); ++k) {
    const Vec3& n = wet.geom[k].normal;
    q.clear();
    polygon_quadrature(wet.poly(k), wet.size(k), n, degree, q);
    for (const auto& qp : q) {
      double pw = p(qp.x) * qp.w;
      F.head<3>() -= pw * n;
      F.tail<3>() -= pw * (qp.x - origin).cross(n);
    }
  }
  return F;
}

}  // namespace bs::hydro
