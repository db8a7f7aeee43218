// Viscous drag on the wetted surface; see drag.hpp.
#include "hydro/drag.hpp"

namespace bs::hydro {

double projected_area(const WetSurface& wet, const Vec3& e) {
  double front = 0, back = 0;
  for (const auto& g : wet.geom) {
    double c = g.normal.dot(e) * g.area;
    (c > 0 ? front : back) += std::abs(c);
  }
  return std::max(front, back);
}

namespace {

// The panel and normal forms; see drag.hpp. relative_velocity reports the area-weighted mean
// relative velocity and projected_area the front area of the panels moving into the water.
DragResult panel_drag(const WetSurface& wet, const Vec3& origin, const Vec3& v_origin,
                      const Vec3& w, const Waves* waves, double t, const DragOptions& opt) {
  DragResult r;
  const bool wave = waves && waves->enabled();
  const bool normal = opt.model == DragModel::Normal;
  double area = 0, front = 0;
  Vec3 c_area = Vec3::Zero();
  for (const auto& g : wet.geom) {
    area += g.area;
    c_area += g.area * g.centroid;
    const Vec3 u0 = wave ? waves->at(g.centroid, t).vel : Vec3::Zero();
    const Vec3 ur = v_origin + w.cross(g.centroid - origin) - u0;
    r.relative_velocity += g.area * ur;
    const double un = g.normal.dot(ur);
    if (un > 0) front += g.area * un / ur.norm();
    if (!normal && !(un > 0)) continue;
    // normal: -1/2 rho Cd A |u_n| u_n n on every panel; panel: -1/2 rho Cd A (u_n)+ u_r.
    const Vec3 dF = normal ? Vec3(-0.5 * opt.rho * opt.cd * g.area * std::abs(un) * un * g.normal)
                           : Vec3(-0.5 * opt.rho * opt.cd * g.area * un * ur);
    r.wrench.head<3>() += dF;
    r.wrench.tail<3>() += (g.centroid - origin).cross(dF);
  }
  if (area <= 0) return r;
  r.centroid = c_area / area;
  r.relative_velocity /= area;
  r.projected_area = front;
  return r;
}

}  // namespace

DragResult viscous_drag(const WetSurface& wet, const Vec3& origin, const Vec3& v_origin,
                        const Vec3& w, const Waves* waves, double t, const DragOptions& opt) {
  if (opt.model == DragModel::Panel || opt.model == DragModel::Normal) {
    DragResult r = panel_drag(wet, origin, v_origin, w, waves, t, opt);
    double area = 0;
    for (const auto& g : wet.geom) area += g.area;
    const double Rw = std::sqrt(area / (2 * kPi));
    r.wrench.tail<3>() += -0.5 * opt.rho * opt.c_rot * std::pow(Rw, 5) * w.norm() * w;
    return r;
  }
  DragResult r;
  double area = 0;
  Vec3 c = Vec3::Zero();
  for (const auto& g : wet.geom) {
    area += g.area;
    c += g.area * g.centroid;
  }
  if (area <= 0) return r;
  c /= area;
  r.centroid = c;
  Vec3 u0 = (waves && waves->enabled()) ? waves->at(c, t).vel : Vec3::Zero();
  Vec3 ur = v_origin + w.cross(c - origin) - u0;
  r.relative_velocity = ur;
  double speed = ur.norm();
  if (speed > 0) {
    r.projected_area = projected_area(wet, ur / speed);
    Vec3 F = -0.5 * opt.rho * opt.cd * r.projected_area * speed * ur;
    r.wrench.head<3>() = F;
    r.wrench.tail<3>() = (c - origin).cross(F);
  }
  const double Rw = std::sqrt(area / (2 * kPi));
  r.wrench.tail<3>() += -0.5 * opt.rho * opt.c_rot * std::pow(Rw, 5) * w.norm() * w;
  return r;
}

}  // namespace bs::hydro
