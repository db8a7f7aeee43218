// Small shared helpers of the hydro tests: box meshes and the wet surface of a posed mesh.
#pragma once

#include "geometry/panels.hpp"
#include "hydro/clip.hpp"

namespace bs::hydro::test {

// Axis-aligned box [lo, hi] with outward quads.
inline geom::PanelMesh box(const Vec3& lo, const Vec3& hi) {
  geom::PanelMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(
        Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()));
  m.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

// Split every face of a mesh into n x n sub-quads (quads only) for finer panelling.
inline geom::PanelMesh subdivide_quads(const geom::PanelMesh& m, int n) {
  geom::PanelMesh r;
  for (const auto& f : m.faces) {
    const Vec3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]],
               &d = m.vertices[f[3]];
    auto P = [&](double u, double v) {
      return Vec3((1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d);
    };
    const int base = static_cast<int>(r.vertices.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) r.vertices.push_back(P(double(i) / n, double(j) / n));
    auto id = [&](int i, int j) { return base + j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        r.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  }
  return r;  // not welded: fine for integrals, not for geom::check_mesh
}

inline WetSurface wet_surface(const geom::PanelMesh& m, const Mat3& R, const Vec3& X,
                              const Level& L) {
  std::vector<Vec3> pts;
  transform_points(m.vertices, R, X, pts);
  WetSurface w;
  clip_mesh(pts, m.faces, L, w);
  return w;
}

inline WetSurface all_panels(const geom::PanelMesh& m) {
  PlaneLevel everything(Vec3(0, 0, 1e9));
  return wet_surface(m, Mat3::Identity(), Vec3::Zero(), everything);
}

}  // namespace bs::hydro::test
