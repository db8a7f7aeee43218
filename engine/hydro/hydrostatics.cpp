// Calm-water hydrostatics and equilibrium draft; see hydrostatics.hpp.
#include "hydro/hydrostatics.hpp"

#include <sstream>

#include "core/error.hpp"
#include "physics/model.hpp"

namespace bs::hydro {

Hydrostatics calm_water_hydrostatics(const WetSurface& wet, const Vec3& O, double rho, double g,
                                     double mass, const Vec3& cg) {
  Hydrostatics h;
  std::vector<geom::QuadPoint> q;
  double vx = 0, vy = 0, vz = 0, sx = 0, sy = 0;
  for (int k = 0; k < wet.count(); ++k) {
    const Vec3& n = wet.geom[k].normal;
    h.wetted_area += wet.geom[k].area;
    q.clear();
    geom::polygon_quadrature(wet.poly(k), wet.size(k), n, 2, q);
    for (const auto& p : q) {
      const double nz = n.z() * p.w;
      const Vec3 d = p.x - O;
      h.volume += p.x.z() * nz;
      vx += p.x.x() * p.x.z() * nz;
      vy += p.x.y() * p.x.z() * nz;
      vz += 0.5 * p.x.z() * p.x.z() * nz;
      h.waterplane_area -= nz;
      sx -= p.x.x() * nz;
      sy -= p.x.y() * nz;
      h.wp_iyy -= d.x() * d.x() * nz;
      h.wp_ixx -= d.y() * d.y() * nz;
      h.wp_ixy -= d.x() * d.y() * nz;
    }
  }
  if (h.volume > 0) h.buoyancy_centre = Vec3(vx, vy, vz) / h.volume;
  if (h.waterplane_area > 0) h.waterplane_centroid = Vec2(sx, sy) / h.waterplane_area;
  const double rg = rho * g, V = h.volume;
  const Vec3 b = h.buoyancy_centre - O, G = cg - O;
  const double Sx = sx - O.x() * h.waterplane_area, Sy = sy - O.y() * h.waterplane_area;
  Mat6& C = h.stiffness;
  C(2, 2) = rg * h.waterplane_area;
  C(2, 3) = C(3, 2) = rg * Sy;
  C(2, 4) = C(4, 2) = -rg * Sx;
  C(3, 3) = rg * (h.wp_ixx + V * b.z()) - mass * g * G.z();
  C(4, 4) = rg * (h.wp_iyy + V * b.z()) - mass * g * G.z();
  C(3, 4) = C(4, 3) = -rg * h.wp_ixy;
  C(3, 5) = -rg * V * b.x() + mass * g * G.x();
  C(4, 5) = -rg * V * b.y() + mass * g * G.y();
  return h;
}

Equilibrium equilibrium_heave(const geom::PanelMesh& hull, const Mat3& R, const Vec3& X, double rho,
                              double mass) {
  Equilibrium e;
  std::vector<Vec3> pts;
  WetSurface wet;
  const PlaneLevel calm;
  double zmin = 1e300, zmax = -1e300;
  transform_points(hull.vertices, R, Vec3::Zero(), pts);
  for (const auto& p : pts) {
    zmin = std::min(zmin, p.z());
    zmax = std::max(zmax, p.z());
  }
  const double target = mass / rho;
  // V(z) is monotone in the origin height z: bracket between fully submerged and dry.
  auto volume = [&](double z, double* awp) {
    std::vector<Vec3> moved(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) moved[i] = pts[i] + Vec3(X.x(), X.y(), z);
    clip_mesh(moved, hull.faces, calm, wet);
    Hydrostatics h = calm_water_hydrostatics(wet, Vec3::Zero(), rho, 1.0, 0.0, Vec3::Zero());
    if (awp) *awp = h.waterplane_area;
    return h.volume;
  };
  double lo = -zmax, hi = -zmin;  // origin heights: fully submerged .. dry
  const double vmax = volume(lo, nullptr);
  if (!(target > 0) || target >= vmax) {
    std::ostringstream s;
    s << "the hull cannot float: mass " << mass << " kg needs " << target
      << " m^3 displaced but the hull encloses " << vmax << " m^3";
    throw InputError(s.str());
  }
  double z = X.z();
  z = std::clamp(z, lo, hi);
  for (e.iterations = 1; e.iterations <= 100; ++e.iterations) {
    double awp = 0;
    double f = volume(z, &awp) - target;  // decreasing in z
    if (std::abs(f) <= 1e-13 * target) break;
    if (f > 0)
      lo = z;
    else
      hi = z;
    double zn = awp > 0 ? z + f / awp : 0.5 * (lo + hi);
    if (!(zn > lo && zn < hi)) zn = 0.5 * (lo + hi);
    if (std::abs(zn - z) < 1e-14 * (zmax - zmin)) {
      z = zn;
      break;
    }
    z = zn;
  }
  e.heave = z;
  e.draft = -(zmin + z);
  return e;
}

double model_equilibrium_heave(const Model& m) {
  const Vec3& e = m.init_euler;
  const Mat3 R = quat_from_euler(e.x(), e.y(), e.z()).toRotationMatrix();
  const Vec3 X(m.init_position.x(), m.init_position.y(), 0.0);
  return equilibrium_heave(m.hull.geometry->mesh, R, X, m.rho, m.total_mass()).heave;
}

}  // namespace bs::hydro
