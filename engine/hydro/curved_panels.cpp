// Curved-panel corrections of the source problems; see curved_panels.hpp.
#include "hydro/curved_panels.hpp"

#include <algorithm>
#include <cmath>

namespace bs::hydro {

namespace {

// 7-point degree-5 rule on a triangle (Radon): barycentric points and weights (sum 1).
struct TriRule {
  double a[7], b[7], c[7], w[7];
};
const TriRule& radon7() {
  static const TriRule r = [] {
    TriRule t{};
    const double s = std::sqrt(15.0);
    const double a1 = (6 - s) / 21, b1 = (9 + 2 * s) / 21, w1 = (155 - s) / 1200;
    const double a2 = (6 + s) / 21, b2 = (9 - 2 * s) / 21, w2 = (155 + s) / 1200;
    const double pts[7][4] = {{1.0 / 3, 1.0 / 3, 1.0 / 3, 9.0 / 40},
                              {a1, a1, b1, w1},
                              {a1, b1, a1, w1},
                              {b1, a1, a1, w1},
                              {a2, a2, b2, w2},
                              {a2, b2, a2, w2},
                              {b2, a2, a2, w2}};
    for (int k = 0; k < 7; ++k) {
      t.a[k] = pts[k][0];
      t.b[k] = pts[k][1];
      t.c[k] = pts[k][2];
      t.w[k] = pts[k][3];
    }
    return t;
  }();
  return r;
}

// Dipole sheet of density w along nu at point p, seen from x: potential and gradient.
inline void add_dipole(const Vec3& p, double w, const Vec3& nu, const Vec3& x, Influence& out) {
  const Vec3 d = x - p;
  const double r2 = d.squaredNorm();
  if (!(r2 > 0)) return;
  const double r = std::sqrt(r2), ir3 = 1.0 / (r2 * r);
  const double nd = nu.dot(d);
  out.phi += w * nd * ir3;
  out.grad += w * ir3 * (nu - 3.0 * nd / r2 * d);
}

}  // namespace

CurvedHull make_curved_hull(const geom::PanelMesh& m, double crease_deg) {
  CurvedHull h;
  h.mesh = m;
  h.mean_curvature = geom::face_mean_curvature(m, crease_deg);
  const int F = m.face_count();
  h.face_geom.resize(F);
  std::vector<std::vector<std::pair<int, int>>> incident(m.vertices.size());
  for (int f = 0; f < F; ++f) {
    std::vector<Vec3> poly;
    for (int id : m.faces[f]) poly.push_back(m.vertices[id]);
    h.face_geom[f] = geom::polygon_geometry(poly);
    for (size_t k = 0; k < m.faces[f].size(); ++k)
      incident[m.faces[f][k]].push_back({f, static_cast<int>(k)});
  }
  const double cos_crease = std::cos(crease_deg * kPi / 180.0);
  h.corner_normal.resize(F);
  for (int f = 0; f < F; ++f) {
    const auto& fc = m.faces[f];
    const Vec3& nf = h.face_geom[f].normal;
    h.corner_normal[f].resize(fc.size());
    for (size_t k = 0; k < fc.size(); ++k) {
      Vec3 s = Vec3::Zero();
      for (auto [g, c] : incident[fc[k]]) {
        const Vec3& ng = h.face_geom[g].normal;
        if (ng.dot(nf) < cos_crease) continue;
        const auto& gc = m.faces[g];
        const int n = static_cast<int>(gc.size());
        const Vec3& o = m.vertices[gc[c]];
        const Vec3 e1 = m.vertices[gc[(c + 1) % n]] - o, e2 = m.vertices[gc[(c + n - 1) % n]] - o;
        const double ang = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
        s += ang * ng;
      }
      const double sn = s.norm();
      h.corner_normal[f][k] = sn > 0 ? Vec3(s / sn) : nf;
    }
  }
  return h;
}

std::vector<Mat3> face_shape_operators(const CurvedHull& h) {
  std::vector<Mat3> out(h.mesh.faces.size(), Mat3::Zero());
  for (size_t f = 0; f < h.mesh.faces.size(); ++f) {
    const auto& fc = h.mesh.faces[f];
    const Vec3 n = h.face_geom[f].normal, c = h.face_geom[f].centroid;
    const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    Vec3 nm = Vec3::Zero();
    for (const Vec3& nk : h.corner_normal[f]) nm += nk;
    nm /= static_cast<double>(fc.size());
    // Unknowns (s11, s12, s22) of S in (e1, e2): dn . e_i = sum_j s_ij dx . e_j per corner.
    Eigen::MatrixXd M(2 * fc.size(), 3);
    Eigen::VectorXd r(2 * fc.size());
    for (size_t k = 0; k < fc.size(); ++k) {
      const Vec3 dx = h.mesh.vertices[fc[k]] - c, dn = h.corner_normal[f][k] - nm;
      const double x1 = dx.dot(e1), x2 = dx.dot(e2);
      M.row(2 * k) << x1, x2, 0;
      M.row(2 * k + 1) << 0, x1, x2;
      r(2 * k) = dn.dot(e1);
      r(2 * k + 1) = dn.dot(e2);
    }
    const Eigen::Vector3d s = M.colPivHouseholderQr().solve(r);
    out[f] = s(0) * e1 * e1.transpose() + s(1) * (e1 * e2.transpose() + e2 * e1.transpose()) +
             s(2) * e2 * e2.transpose();
  }
  return out;
}

double CurvedHull::offset(int f, const Vec3& p) const {
  const auto& fc = mesh.faces[f];
  const int n = static_cast<int>(fc.size());
  const Vec3& nu = face_geom[f].normal;
  const double scale = std::max(face_geom[f].diameter, 1e-300);
  // Mean-value coordinates (signed half-angle tangents, robust on edges and at vertices).
  // Two scratch arrays of n doubles, on the stack for ordinary polygons.
  double buf[32];
  std::vector<double> heap;
  double* lam = buf;
  if (n > 16) {
    heap.resize(2 * n);
    lam = heap.data();
  }
  double* th = lam + n;
  std::fill(lam, lam + n, 0.0);
  bool done = false;
  for (int k = 0; k < n && !done; ++k) {
    const Vec3 a = mesh.vertices[fc[k]] - p;
    if (a.norm() < 1e-12 * scale) {
      lam[k] = 1;
      done = true;
    }
  }
  for (int k = 0; k < n && !done; ++k) {  // on an edge: linear along it
    const Vec3 &va = mesh.vertices[fc[k]], &vb = mesh.vertices[fc[(k + 1) % n]];
    const Vec3 e = vb - va;
    const double L2 = e.squaredNorm();
    if (L2 <= 0) continue;
    const double t = (p - va).dot(e) / L2;
    if (t > 0 && t < 1 && (p - va - t * e).norm() < 1e-9 * scale) {
      lam[k] = 1 - t;
      lam[(k + 1) % n] = t;
      done = true;
    }
  }
  if (!done) {
    for (int k = 0; k < n; ++k) {
      const Vec3 a = mesh.vertices[fc[k]] - p, b = mesh.vertices[fc[(k + 1) % n]] - p;
      const double s = nu.dot(a.cross(b)), c = a.dot(b), ab = a.norm() * b.norm();
      // tan(angle / 2) = sin / (1 + cos) = (1 - cos) / sin: the first form loses every digit as
      // the angle nears pi (p next to the edge a-b, e.g. inside a thin cut sliver), the second
      // as it nears 0.
      th[k] = c >= 0 ? s / (ab + c) : (ab - c) / s;
    }
    double sum = 0;
    for (int k = 0; k < n; ++k) {
      const double r = (mesh.vertices[fc[k]] - p).norm();
      lam[k] = (th[(k + n - 1) % n] + th[k]) / r;
      sum += lam[k];
    }
    if (!(std::abs(sum) > 0)) return 0.0;
    for (int k = 0; k < n; ++k) lam[k] /= sum;
  }
  double w = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3& nk = corner_normal[f][k];
    w += lam[k] * (mesh.vertices[fc[k]] - p).dot(nk) * nk.dot(nu);
  }
  return alpha * w;
}

void CurvedWet::build(const WetSurface& wet, const CurvedHull& hull, const Mat3& R, const Vec3& X) {
  const int N = wet.count();
  collocation.resize(N);
  curvature.resize(N);
  moment.assign(N, 0.0);
  qstart.assign(1, 0);
  qp.clear();
  qw.clear();
  const TriRule& rule = radon7();
  const Mat3 Rt = R.transpose();
  for (int k = 0; k < N; ++k) {
    const geom::PanelGeom& g = wet.geom[k];
    const int f = wet.face[k];
    curvature[k] = hull.mean_curvature[f];
    auto lift = [&](const Vec3& p) { return hull.offset(f, Rt * (p - X)); };
    collocation[k] = g.centroid + lift(g.centroid) * g.normal;
    const Vec3* v = wet.poly(k);
    const int n = wet.size(k);
    for (int e = 0; e < n; ++e) {
      const Vec3 &A = g.centroid, &B = v[e], &C = v[(e + 1) % n];
      const double area = 0.5 * (B - A).cross(C - A).dot(g.normal);
      if (!(std::abs(area) > 0)) continue;
      for (int q = 0; q < 7; ++q) {
        const Vec3 p = rule.a[q] * A + rule.b[q] * B + rule.c[q] * C;
        const double w = area * rule.w[q] * lift(p);
        qp.push_back(p);
        qw.push_back(w);
        moment[k] += w;
      }
    }
    qstart.push_back(static_cast<int>(qp.size()));
  }
}

Influence CurvedWet::bulge(int k, const WetSurface& wet, const Vec3& x, double far_factor) const {
  Influence out;
  const geom::PanelGeom& g = wet.geom[k];
  const double r2 = (x - g.centroid).squaredNorm();
  const double near = std::min(far_factor, kBulgeNear);
  if (far_factor > 0 && r2 > near * near * g.diameter * g.diameter) {
    add_dipole(g.centroid, moment[k], g.normal, x, out);
    return out;
  }
  for (int q = qstart[k]; q < qstart[k + 1]; ++q) add_dipole(qp[q], qw[q], g.normal, x, out);
  return out;
}

}  // namespace bs::hydro
