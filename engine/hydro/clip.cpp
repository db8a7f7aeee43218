// Panel clipping against a level function; see clip.hpp.
#include "hydro/clip.hpp"

#include <algorithm>

namespace bs::hydro {

double WetSurface::area() const {
  double a = 0;
  for (const auto& g : geom) a += g.area;
  return a;
}

void WetSurface::clear() {
  points.clear();
  start.assign(1, 0);
  face.clear();
  geom.clear();
  cut.clear();
  waterline.clear();
}

namespace {
// Point on edge a->b where the level vanishes; sa < 0 < sb or sb < 0 < sa.
Vec3 crossing(const Vec3& a, double sa, const Vec3& b, double sb, const Level& L) {
  double t0 = 0, t1 = 1, f0 = sa, f1 = sb;
  double t = f0 / (f0 - f1);
  if (L.linear()) return a + t * (b - a);
  // Illinois regula falsi: superlinear, stays bracketed.
  int side = 0;
  for (int it = 0; it < 30; ++it) {
    Vec3 p = a + t * (b - a);
    double f = L(p);
    if (std::abs(f) <= 1e-13 * (1 + (b - a).norm()) || (t1 - t0) < 1e-14) return p;
    if ((f < 0) == (f0 < 0)) {
      t0 = t;
      f0 = f;
      if (side == -1) f1 *= 0.5;
      side = -1;
    } else {
      t1 = t;
      f1 = f;
      if (side == 1) f0 *= 0.5;
      side = 1;
    }
    t = (t0 * f1 - t1 * f0) / (f1 - f0);
  }
  return a + t * (b - a);
}
// Exact zeros count as wet (a vertex on the surface belongs to the wet side).
inline bool wet(double s) {
  return s <= 0;
}
}  // namespace

int clip_polygon(const Vec3* v, const double* s, int n, const Level& L, std::vector<Vec3>& out,
                 std::vector<std::array<Vec3, 2>>* cut) {
  bool all_wet = true, all_dry = true;
  for (int i = 0; i < n; ++i) {
    all_wet = all_wet && wet(s[i]);
    all_dry = all_dry && !wet(s[i]);
  }
  if (all_dry) return 0;
  const size_t first = out.size();
  if (all_wet) {
    out.insert(out.end(), v, v + n);
    return n;
  }
  // Sutherland-Hodgman against one (curved) half-space; exits and entries alternate.
  std::vector<Vec3> exits;
  std::vector<Vec3> entries;
  int first_event = 0;  // +1 if the first crossing is an exit
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const bool wi = wet(s[i]), wj = wet(s[j]);
    if (wi) out.push_back(v[i]);
    if (wi != wj) {
      // A vertex exactly on the surface (s = 0) is its own crossing point.
      Vec3 p = s[i] == 0 ? v[i] : s[j] == 0 ? v[j] : crossing(v[i], s[i], v[j], s[j], L);
      if (s[i] != 0 && s[j] != 0) out.push_back(p);
      if (wi) {
        exits.push_back(p);
        if (!first_event) first_event = 1;
      } else {
        entries.push_back(p);
        if (!first_event) first_event = -1;
      }
    }
  }
  if (cut) {
    // Along the wet boundary an exit is followed (through the air) by the next entry.
    const size_t m = std::min(exits.size(), entries.size());
    for (size_t k = 0; k < m; ++k) {
      const Vec3& e = exits[k];
      const Vec3& in = first_event == 1 ? entries[k] : entries[(k + 1) % entries.size()];
      if ((in - e).squaredNorm() > 0) cut->push_back({e, in});
    }
  }
  return static_cast<int>(out.size() - first);
}

void clip_mesh(const std::vector<Vec3>& vertices, const std::vector<std::vector<int>>& faces,
               const Level& L, WetSurface& out) {
  out.clear();
  std::vector<double> s(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) s[i] = L(vertices[i]);
  std::vector<Vec3> pv;
  std::vector<double> ps;
  for (int fi = 0; fi < static_cast<int>(faces.size()); ++fi) {
    const auto& f = faces[fi];
    const int n = static_cast<int>(f.size());
    pv.resize(n);
    ps.resize(n);
    for (int i = 0; i < n; ++i) {
      pv[i] = vertices[f[i]];
      ps[i] = s[f[i]];
    }
    const size_t before = out.points.size();
    const int m = clip_polygon(pv.data(), ps.data(), n, L, out.points, &out.waterline);
    if (m < 3) {
      out.points.resize(before);
      continue;
    }
    geom::PanelGeom g = geom::polygon_geometry(out.points.data() + before, m);
    if (g.area <= 1e-12 * g.diameter * g.diameter) {
      out.points.resize(before);
      continue;
    }
    out.start.push_back(static_cast<int>(out.points.size()));
    out.face.push_back(fi);
    out.geom.push_back(g);
    out.cut.push_back(m != n ||
                      !std::all_of(ps.begin(), ps.end(), [](double x) { return x <= 0; }));
  }
}

void transform_points(const std::vector<Vec3>& body, const Mat3& R, const Vec3& X,
                      std::vector<Vec3>& out) {
  out.resize(body.size());
  for (size_t i = 0; i < body.size(); ++i) out[i] = X + R * body[i];
}

}  // namespace bs::hydro
