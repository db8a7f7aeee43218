// Body-exact hydrostatic and Froude-Krylov pressure integration; see froude_krylov.hpp.
#include "hydro/froude_krylov.hpp"

namespace bs::hydro {

PressureLoads incident_pressure_loads(const WetSurface& wet, const Waves& waves, double t,
                                      const Vec3& origin, const IncidentPressureOptions& opt) {
  PressureLoads L;
  std::vector<QuadPoint> q;
  const bool waves_on = waves.enabled() && waves.ramp(t) > 0;
  for (int k = 0; k < wet.count(); ++k) {
    const Vec3& n = wet.geom[k].normal;
    q.clear();
    polygon_quadrature(wet.poly(k), wet.size(k), opt.degree, q);
    for (const auto& qp : q) {
      const Vec3 rn = (qp.x - origin).cross(n);
      const double phs = -opt.rho * opt.g * qp.x.z();
      L.hydrostatic.head<3>() -= phs * qp.w * n;
      L.hydrostatic.tail<3>() -= phs * qp.w * rn;
      if (!waves_on) continue;
      const WavePoint wp = waves.at(qp.x, t);
      double pfk = -opt.rho * wp.phi_t;
      if (opt.quadratic) pfk -= 0.5 * opt.rho * wp.vel.squaredNorm();
      L.froude_krylov.head<3>() -= pfk * qp.w * n;
      L.froude_krylov.tail<3>() -= pfk * qp.w * rn;
    }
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
    polygon_quadrature(wet.poly(k), wet.size(k), degree, q);
    for (const auto& qp : q) {
      double pw = p(qp.x) * qp.w;
      F.head<3>() -= pw * n;
      F.tail<3>() -= pw * (qp.x - origin).cross(n);
    }
  }
  return F;
}

}  // namespace bs::hydro
