// Curved-panel corrections (hydro/curved_panels.hpp): no bulge on flat faces, the Phong offset
// against the exact sphere, the dipole far field against the quadrature, and the bulge
// against a brute-force sum over the lifted source sheet.
#include <gtest/gtest.h>

#include "geometry/hull.hpp"
#include "hydro/curved_panels.hpp"
#include "hydro/util.hpp"

using namespace bs;
using namespace bs::hydro;

TEST(CurvedPanels, FlatFacesHaveNoBulge) {
  geom::PanelMesh b = test::box(Vec3(-1, -0.5, -0.3), Vec3(1, 0.5, 0.2));
  CurvedHull h = make_curved_hull(b);  // 90 degree edges are creases
  WetSurface w = test::all_panels(b);
  CurvedWet cw;
  cw.build(w, h, Mat3::Identity(), Vec3::Zero());
  for (int k = 0; k < w.count(); ++k) {
    EXPECT_NEAR(cw.moment[k], 0.0, 1e-15);
    EXPECT_LT((cw.collocation[k] - w.geom[k].centroid).norm(), 1e-15);
    EXPECT_EQ(cw.curvature[k], 0.0);
  }
}

TEST(CurvedPanels, PhongOffsetMatchesSphere) {
  // Inscribed uv sphere: the smooth surface above a face lies on the sphere to leading order.
  const double R = 0.5;
  for (int n : {16, 32}) {
    geom::PanelMesh m = geom::make_uv_sphere(R, n, n / 2);
    CurvedHull h = make_curved_hull(m);
    double worst = 0, sag = 0;
    for (int f = 0; f < m.face_count(); ++f) {
      const geom::PanelGeom& g = h.face_geom[f];
      const Vec3 p = g.centroid;
      const double w = h.offset(f, p);
      const double pn = p.dot(g.normal);
      const double exact = -pn + std::sqrt(pn * pn - p.squaredNorm() + R * R);
      worst = std::max(worst, std::abs(w - exact));
      sag = std::max(sag, exact);
    }
    std::printf("uv sphere %dx%d: max centroid sagitta %.3e m, Phong error %.3e m\n", n, n / 2, sag,
                worst);
    EXPECT_LT(worst, 0.15 * sag);
  }
  // Vertices stay on the surface: zero offset there.
  geom::PanelMesh m = geom::make_uv_sphere(R, 12, 6);
  CurvedHull h = make_curved_hull(m);
  for (int f = 0; f < m.face_count(); ++f)
    for (int id : m.faces[f]) EXPECT_NEAR(h.offset(f, m.vertices[id]), 0.0, 1e-12);
}

TEST(CurvedPanels, BulgeMatchesFineCurvedPatchAndFarDipole) {
  // One face of a hemisphere hull: the change of its influence when its source sheet moves onto
  // the smooth (Phong) surface, against the first-order bulge (dipole sheet).
  geom::PanelMesh m = geom::hemisphere_panels(0.25, 0.1, 16, 9, true);
  CurvedHull h = make_curved_hull(m);
  WetSurface w = test::all_panels(m);
  CurvedWet cw;
  cw.build(w, h, Mat3::Identity(), Vec3::Zero());
  const int k = 16 * 4 + 3;  // a quad on the sphere
  const geom::PanelGeom& g = w.geom[k];
  ASSERT_EQ(w.size(k), 4);
  const Vec3* v = w.poly(k);
  auto lift = [&](const Vec3& p) { return Vec3(p + h.offset(w.face[k], p) * g.normal); };
  // Each flat area element keeps its source strength and moves onto the smooth surface:
  // brute-force midpoint sums over 4 x 64^2 sub-triangles, lifted minus flat.
  const int M = 64;
  auto fine = [&](const Vec3& x) {
    Influence sum;
    for (int e = 0; e < 4; ++e) {
      const Vec3 &A = g.centroid, &B = v[e], &C = v[(e + 1) % 4];
      const double da = 0.5 * (B - A).cross(C - A).norm() / (M * M);
      auto add = [&](double i, double j) {
        const Vec3 p = A + (B - A) * (i / M) + (C - A) * (j / M);
        const Influence a = point_source(lift(p), x), b = point_source(p, x);
        sum.phi += da * (a.phi - b.phi);
        sum.grad += da * (a.grad - b.grad);
      };
      for (int i = 0; i < M; ++i)
        for (int j = 0; i + j < M; ++j) {
          add(i + 1.0 / 3, j + 1.0 / 3);
          if (i + j + 1 < M) add(i + 2.0 / 3, j + 2.0 / 3);
        }
    }
    return sum;
  };
  for (double dist : {0.8, 1.2, 2.0}) {  // panel diameters from the centroid, sideways
    const Vec3 x = lift(g.centroid) + dist * g.diameter * (v[1] - v[0]).normalized();
    const Influence ref = fine(x);
    const Influence b = cw.bulge(k, w, x, 3.0);
    const double dref = ref.grad.norm(), err = (b.grad - ref.grad).norm();
    std::printf("bulge at %.1f diameters: |d grad| %.4e, first-order error %.2f %%\n", dist, dref,
                100 * err / dref);
    EXPECT_LT(err, 0.1 * dref);
  }
  // Far away the point dipole and the quadrature agree.
  const Vec3 xf = g.centroid + 4.0 * g.diameter * g.normal;
  const Influence far = cw.bulge(k, w, xf, 3.0), near = cw.bulge(k, w, xf, 100.0);
  EXPECT_NEAR(far.phi, near.phi, 0.02 * std::abs(near.phi));
  EXPECT_LT((far.grad - near.grad).norm(), 0.03 * near.grad.norm());
}

// A wave barely above the equator cuts slivers a fraction of a micrometre high off the topside
// panels; their bulges must stay finite (they made the weak-scatterer matrix non-finite at the
// first steps of a run: the mean-value coordinates lost every digit next to an edge).
TEST(CurvedPanels, ThinCutSliversStayFinite) {
  const geom::PanelMesh hull = geom::hemisphere_panels(1, 0.4, 12, 6, true);
  const CurvedHull ch = make_curved_hull(hull);
  for (double h : {1e-6, 1e-7, 1e-8, 1e-9, 1e-11}) {
    WetSurface wet;
    clip_mesh(hull.vertices, hull.faces, PlaneLevel(Vec3(0, 0, h)), wet);
    CurvedWet cw;
    cw.build(wet, ch, Mat3::Identity(), Vec3::Zero());
    for (int k = 0; k < wet.count(); ++k) {
      const Influence b = cw.bulge(k, wet, Vec3(1.3, 0.1, 0.0), 4.0);
      ASSERT_TRUE(std::isfinite(b.phi) && b.grad.allFinite() && std::isfinite(cw.moment[k]) &&
                  cw.collocation[k].allFinite())
          << "sliver height " << h << ", panel " << k;
    }
  }
}

// The shape operator (grad_s n) of the smooth surface per face: I_t / R on a sphere (eigenvalues
// 1/R in the face's plane, 0 along its normal), e_theta e_theta / R on a cylinder's side, 0 on a
// box, within the corner normals' discretization (a few per cent at 16 sections).
TEST(CurvedPanels, ShapeOperatorOfSphereCylinderAndBox) {
  const double R = 0.5;
  geom::PanelMesh m = geom::make_uv_sphere(R, 32, 16);
  const CurvedHull sh = make_curved_hull(m);
  const std::vector<Mat3> S = face_shape_operators(sh);
  double worst = 0;
  for (int f = 0; f < m.face_count(); ++f) {
    const geom::PanelGeom& g = sh.face_geom[f];
    if (g.centroid.head<2>().norm() < 0.3 * R) continue;  // the pole caps' fans
    const Mat3 Pt = Mat3::Identity() - g.normal * g.normal.transpose();
    worst = std::max(worst, (S[f] - Pt / R).norm() * R);
    EXPECT_NEAR((S[f] * g.normal).norm(), 0.0, 1e-12);
    EXPECT_NEAR((S[f] - S[f].transpose()).norm(), 0.0, 1e-12);
  }
  std::printf("sphere R %.2f, 32 x 16: largest |S - I_t / R| R = %.4f\n", R, worst);
  EXPECT_LT(worst, 0.05);

  // Cylinder side of the hemisphere hull's freeboard: curvature 1/R around, 0 along z.
  geom::PanelMesh h = geom::hemisphere_panels(1.0, 0.4, 24, 12, true);
  const CurvedHull ch = make_curved_hull(h);
  const std::vector<Mat3> Sh = face_shape_operators(ch);
  int side = 0;
  for (int f = 0; f < h.face_count(); ++f) {
    const geom::PanelGeom& g = ch.face_geom[f];
    if (g.centroid.z() < 0.1 || g.centroid.z() > 0.3 || std::abs(g.normal.z()) > 1e-9) continue;
    const Vec3 et = Vec3::UnitZ().cross(g.normal);
    EXPECT_NEAR(et.dot(Sh[f] * et), 1.0, 0.05) << "face " << f;
    EXPECT_NEAR(Vec3::UnitZ().dot(Sh[f] * Vec3::UnitZ()), 0.0, 1e-9) << "face " << f;
    ++side;
  }
  EXPECT_GT(side, 0);

  geom::PanelMesh b = test::box(Vec3(-1, -0.5, -0.3), Vec3(1, 0.5, 0.2));
  for (const Mat3& s : face_shape_operators(make_curved_hull(b))) EXPECT_LT(s.norm(), 1e-12);
}
