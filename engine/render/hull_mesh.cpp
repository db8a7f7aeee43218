// Hull vertex array and profile (see hull_mesh.hpp).
#include "render/hull_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace bs::render {

std::vector<float> hull_vertices(const SurfaceMesh& mesh) {
  const size_t nt = mesh.triangles.size();
  std::vector<Vec3> fn(nt);
  std::vector<double> area(nt);
  std::vector<std::vector<int>> around(mesh.vertices.size());
  for (size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 c = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                       .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
    area[t] = c.norm();
    fn[t] = area[t] > 0 ? Vec3(c / area[t]) : Vec3(Vec3::UnitZ());
    for (int k = 0; k < 3; ++k) around[tri[k]].push_back(static_cast<int>(t));
  }
  const double crease = std::cos(40 * kDegToRad);
  std::vector<float> v;
  v.reserve(nt * 18);
  for (size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int vi = mesh.triangles[t][k];
      Vec3 n = Vec3::Zero();
      for (int o : around[vi])
        if (fn[o].dot(fn[t]) >= crease) n += area[o] * fn[o];
      n = n.norm() > 0 ? Vec3(n.normalized()) : fn[t];
      push(v, mesh.vertices[vi]);
      push(v, n);
    }
  return v;
}

HullProfile hull_profile(const SurfaceMesh& mesh) {
  HullProfile p;
  p.zmin = 1e300;
  p.zmax = -1e300;
  for (const auto& v : mesh.vertices) {
    p.zmin = std::min(p.zmin, v.z());
    p.zmax = std::max(p.zmax, v.z());
    p.bound = std::max(p.bound, v.norm());
  }
  if (!(p.zmax > p.zmin)) return p;
  for (int i = 0; i < kProfile; ++i) {
    const double z = p.zmin + (p.zmax - p.zmin) * i / (kProfile - 1);
    double r = 0;
    for (const auto& tri : mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        const Vec3& a = mesh.vertices[tri[k]];
        const Vec3& b = mesh.vertices[tri[(k + 1) % 3]];
        if ((a.z() - z) * (b.z() - z) > 0) continue;
        const double s = a.z() == b.z() ? 0.0 : (z - a.z()) / (b.z() - a.z());
        const Vec3 q = a + s * (b - a);
        r = std::max(r, q.head<2>().norm());
        if (a.z() == b.z()) r = std::max(r, b.head<2>().norm());
      }
    p.r[static_cast<size_t>(i)] = static_cast<float>(r);
  }
  return p;
}

}  // namespace bs::render
