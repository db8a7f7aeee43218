// Panel geometry, polygon quadrature, mesh checks and volume integrals; see panels.hpp.
#include "geometry/panels.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <sstream>

namespace bs::geom {

PanelGeom polygon_geometry(const Vec3* v, int n) {
  PanelGeom g;
  if (n < 3) return g;
  // Newell's normal: exact for planar polygons, a robust average otherwise.
  Vec3 nn = Vec3::Zero();
  for (int i = 0; i < n; ++i) nn += v[i].cross(v[(i + 1) % n]);
  double a2 = nn.norm();
  g.area = 0.5 * a2;
  g.normal = a2 > 0 ? Vec3(nn / a2) : Vec3::UnitZ();
  // Area centroid from the fan about vertex 0 (signed areas projected on the normal).
  Vec3 c = Vec3::Zero();
  double at = 0;
  for (int i = 1; i + 1 < n; ++i) {
    double a = 0.5 * (v[i] - v[0]).cross(v[i + 1] - v[0]).dot(g.normal);
    c += a * (v[0] + v[i] + v[i + 1]) / 3.0;
    at += a;
  }
  if (at != 0) {
    g.centroid = c / at;
  } else {
    for (int i = 0; i < n; ++i) g.centroid += v[i];
    g.centroid /= n;
  }
  double d2 = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) d2 = std::max(d2, (v[i] - v[j]).squaredNorm());
  g.diameter = std::sqrt(d2);
  return g;
}

double polygon_nonplanarity(const std::vector<Vec3>& v, const PanelGeom& g) {
  double d = 0;
  for (const auto& p : v) d = std::max(d, std::abs((p - g.centroid).dot(g.normal)));
  return d;
}

namespace {
struct TriRule {
  std::vector<std::array<double, 3>> bary;
  std::vector<double> w;  // sum 1
};
const TriRule& rule(int degree) {
  static const TriRule r1{{{1.0 / 3, 1.0 / 3, 1.0 / 3}}, {1.0}};
  static const TriRule r2{
      {{2.0 / 3, 1.0 / 6, 1.0 / 6}, {1.0 / 6, 2.0 / 3, 1.0 / 6}, {1.0 / 6, 1.0 / 6, 2.0 / 3}},
      {1.0 / 3, 1.0 / 3, 1.0 / 3}};
  static const TriRule r5 = [] {
    TriRule r;
    const double s15 = std::sqrt(15.0);
    const double a1 = (6 - s15) / 21, a2 = (6 + s15) / 21;
    const double w1 = (155 - s15) / 1200, w2 = (155 + s15) / 1200;
    r.bary.push_back({1.0 / 3, 1.0 / 3, 1.0 / 3});
    r.w.push_back(9.0 / 40);
    for (auto [a, w] : {std::pair{a1, w1}, std::pair{a2, w2}}) {
      const double b = 1 - 2 * a;
      r.bary.push_back({a, a, b});
      r.bary.push_back({a, b, a});
      r.bary.push_back({b, a, a});
      for (int k = 0; k < 3; ++k) r.w.push_back(w);
    }
    return r;
  }();
  return degree <= 1 ? r1 : degree == 2 ? r2 : r5;
}
}  // namespace

void polygon_quadrature(const Vec3* v, int n, int degree, std::vector<QuadPoint>& out) {
  if (n < 3) return;
  polygon_quadrature(v, n, polygon_geometry(v, n).normal, degree, out);
}

void polygon_quadrature(const Vec3* v, int n, const Vec3& normal, int degree,
                        std::vector<QuadPoint>& out) {
  if (n < 3) return;
  const TriRule& r = rule(degree);
  for (int i = 1; i + 1 < n; ++i) {
    const Vec3 &a = v[0], &b = v[i], &c = v[i + 1];
    double area = 0.5 * (b - a).cross(c - a).dot(normal);
    if (area == 0) continue;
    for (size_t k = 0; k < r.w.size(); ++k)
      out.push_back({r.bary[k][0] * a + r.bary[k][1] * b + r.bary[k][2] * c, r.w[k] * area});
  }
}

VolumeProps volume_properties(const PanelMesh& m) {
  // V = 1/3 sum (x . n) dA over fan triangles (tetrahedra from the origin); centroid likewise.
  VolumeProps p;
  Vec3 c = Vec3::Zero();
  for (const auto& f : m.faces) {
    const Vec3& a = m.vertices[f[0]];
    for (size_t i = 1; i + 1 < f.size(); ++i) {
      const Vec3 &b = m.vertices[f[i]], &d = m.vertices[f[i + 1]];
      double v6 = a.dot(b.cross(d));  // 6 x signed tetra volume
      p.volume += v6 / 6.0;
      c += v6 / 6.0 * (a + b + d) / 4.0;
      p.surface_area += 0.5 * (b - a).cross(d - a).norm();
    }
  }
  p.centroid = p.volume != 0 ? Vec3(c / p.volume) : Vec3::Zero();
  return p;
}

MeshCheck check_mesh(const PanelMesh& m, double area_tol) {
  MeshCheck r;
  auto list = [](const std::vector<int>& ids) {
    std::ostringstream s;
    for (size_t i = 0; i < ids.size() && i < 8; ++i) s << (i ? ", " : "") << ids[i];
    if (ids.size() > 8) s << ", ... (" << ids.size() << " in all)";
    return s.str();
  };
  if (m.faces.empty()) {
    r.errors.push_back("the mesh has no faces");
    return r;
  }
  Vec3 lo = m.vertices.empty() ? Vec3::Zero() : m.vertices[0], hi = lo;
  for (const auto& v : m.vertices) {
    if (!v.allFinite()) {
      r.errors.push_back("the mesh has non-finite vertex coordinates");
      return r;
    }
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double diag = (hi - lo).norm();
  std::vector<int> degenerate, bad_index;
  // Directed edge -> faces using it.
  std::map<std::pair<int, int>, std::vector<int>> directed;
  for (int fi = 0; fi < m.face_count(); ++fi) {
    const auto& f = m.faces[fi];
    bool idx_ok = f.size() >= 3;
    for (int id : f) idx_ok = idx_ok && id >= 0 && id < static_cast<int>(m.vertices.size());
    if (!idx_ok) {
      bad_index.push_back(fi);
      continue;
    }
    std::vector<Vec3> poly;
    for (int id : f) poly.push_back(m.vertices[id]);
    PanelGeom g = polygon_geometry(poly);
    bool repeated = false;
    for (size_t i = 0; i < f.size(); ++i)
      if (f[i] == f[(i + 1) % f.size()]) repeated = true;
    if (repeated || g.area <= area_tol * diag * diag) {
      degenerate.push_back(fi);
      continue;
    }
    if (g.diameter > 0)
      r.max_nonplanarity = std::max(r.max_nonplanarity, polygon_nonplanarity(poly, g) / g.diameter);
    for (size_t i = 0; i < f.size(); ++i) directed[{f[i], f[(i + 1) % f.size()]}].push_back(fi);
  }
  if (!bad_index.empty())
    r.errors.push_back("faces " + list(bad_index) + " have fewer than 3 vertices or bad indices");
  r.degenerate_faces = static_cast<int>(degenerate.size());
  if (!degenerate.empty())
    r.errors.push_back("degenerate faces (zero area or repeated vertex): " + list(degenerate));
  std::vector<int> open, nonmanifold, misoriented;
  for (const auto& [e, fs] : directed) {
    auto rev = directed.find({e.second, e.first});
    const size_t nrev = rev == directed.end() ? 0 : rev->second.size();
    if (fs.size() > 1) {
      // Same directed edge used twice: neighbours disagree on orientation (or non-manifold).
      if (fs.size() + nrev > 2) {
        nonmanifold.insert(nonmanifold.end(), fs.begin(), fs.end());
      } else {
        misoriented.insert(misoriented.end(), fs.begin(), fs.end());
      }
    } else if (nrev == 0) {
      // Either an open edge or (if the same undirected edge exists with the same direction,
      // handled above) an orientation flip.
      open.push_back(fs[0]);
    } else if (nrev > 1) {
      nonmanifold.push_back(fs[0]);
    }
  }
  auto uniq = [](std::vector<int>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  uniq(open);
  uniq(nonmanifold);
  uniq(misoriented);
  r.open_edges = static_cast<int>(open.size());
  r.nonmanifold_edges = static_cast<int>(nonmanifold.size());
  r.misoriented_edges = static_cast<int>(misoriented.size());
  if (!misoriented.empty())
    r.errors.push_back("inconsistently oriented faces (a shared edge runs the same way in both): " +
                       list(misoriented));
  if (!open.empty())
    r.errors.push_back("the mesh is not closed: faces with a boundary edge: " + list(open));
  if (!nonmanifold.empty())
    r.errors.push_back("non-manifold edges (shared by more than two faces) at faces " +
                       list(nonmanifold));
  if (r.errors.empty()) {
    VolumeProps vp = volume_properties(m);
    if (vp.volume < 0) r.inward = true;
    if (std::abs(vp.volume) <= 1e-12 * diag * diag * diag)
      r.errors.push_back("the mesh encloses no volume");
  }
  return r;
}

std::vector<double> face_mean_curvature(const PanelMesh& m, double crease_deg) {
  const int F = m.face_count();
  std::vector<PanelGeom> g(F);
  for (int f = 0; f < F; ++f) {
    std::vector<Vec3> poly;
    for (int id : m.faces[f]) poly.push_back(m.vertices[id]);
    g[f] = polygon_geometry(poly);
  }
  std::map<std::pair<int, int>, std::vector<int>> edges;  // undirected edge -> faces
  for (int f = 0; f < F; ++f) {
    const auto& fc = m.faces[f];
    for (size_t i = 0; i < fc.size(); ++i) {
      int a = fc[i], b = fc[(i + 1) % fc.size()];
      edges[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  }
  std::vector<double> H(F, 0.0);
  const double crease = crease_deg * kPi / 180.0;
  for (const auto& [e, fs] : edges) {
    if (fs.size() != 2) continue;
    const PanelGeom &g1 = g[fs[0]], &g2 = g[fs[1]];
    double th = std::atan2(g1.normal.cross(g2.normal).norm(), g1.normal.dot(g2.normal));
    if (th > crease) continue;
    if ((g2.centroid - g1.centroid).dot(g2.normal - g1.normal) < 0) th = -th;  // concave
    const double w = 0.25 * (m.vertices[e.first] - m.vertices[e.second]).norm() * th;
    H[fs[0]] += w;
    H[fs[1]] += w;
  }
  for (int f = 0; f < F; ++f) H[f] = g[f].area > 0 ? H[f] / g[f].area : 0.0;
  return H;
}

void flip_faces(PanelMesh& m) {
  for (auto& f : m.faces) std::reverse(f.begin(), f.end());
}

PanelMesh triangulate(const PanelMesh& m) {
  PanelMesh t;
  t.vertices = m.vertices;
  for (const auto& f : m.faces)
    for (size_t i = 1; i + 1 < f.size(); ++i) t.faces.push_back({f[0], f[i], f[i + 1]});
  return t;
}

PanelMesh make_uv_sphere(double R, int nphi, int ntheta, const Vec3& c) {
  PanelMesh m;
  nphi = std::max(nphi, 3);
  ntheta = std::max(ntheta, 2);
  m.vertices.push_back(c + Vec3(0, 0, -R));
  for (int i = 1; i < ntheta; ++i) {
    double th = kPi - kPi * i / ntheta;
    for (int j = 0; j < nphi; ++j) {
      double ph = 2 * kPi * j / nphi;
      m.vertices.push_back(
          c + R * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  }
  m.vertices.push_back(c + Vec3(0, 0, R));
  const int top = static_cast<int>(m.vertices.size()) - 1;
  auto idx = [&](int ring, int j) { return 1 + (ring - 1) * nphi + (j % nphi); };
  for (int j = 0; j < nphi; ++j) m.faces.push_back({0, idx(1, j + 1), idx(1, j)});
  for (int r = 1; r + 1 < ntheta; ++r)
    for (int j = 0; j < nphi; ++j)
      m.faces.push_back({idx(r, j), idx(r, j + 1), idx(r + 1, j + 1), idx(r + 1, j)});
  for (int j = 0; j < nphi; ++j)
    m.faces.push_back({idx(ntheta - 1, j), idx(ntheta - 1, j + 1), top});
  return m;
}

}  // namespace bs::geom
