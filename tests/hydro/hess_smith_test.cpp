// Hess-Smith source panel influence against brute-force quadrature, finite differences, the
// -2 pi jump across the panel and the monopole far field.
#include <gtest/gtest.h>

#include "hydro/hess_smith.hpp"

using namespace bs;
using namespace bs::hydro;

namespace {
// Tensor Gauss-Legendre (3 x 3 per cell) on the bilinear map of a planar quad/triangle.
Influence brute(const std::vector<Vec3>& v, const Vec3& x, int cells) {
  const double g[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  const Vec3 &a = v[0], &b = v[1], &c = v[2], &d = v.size() > 3 ? v[3] : v[2];
  Influence out;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) {
          double u = (i + 0.5 + 0.5 * g[p]) / cells, s = (j + 0.5 + 0.5 * g[q]) / cells;
          Vec3 xu = -(1 - s) * a + (1 - s) * b + s * c - s * d;
          Vec3 xs = -(1 - u) * a - u * b + u * c + (1 - u) * d;
          Vec3 X = (1 - u) * (1 - s) * a + u * (1 - s) * b + u * s * c + (1 - u) * s * d;
          double J = xu.cross(xs).norm() * w[p] * w[q] / (4.0 * cells * cells);
          Vec3 r = x - X;
          double rn = r.norm();
          out.phi += J / rn;
          out.grad -= J * r / (rn * rn * rn);
        }
  return out;
}
}  // namespace

TEST(HessSmith, MatchesBruteForceQuadrature) {
  Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<std::vector<Vec3>> polys = {
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)},
      {R * Vec3(0, 0, 0), R * Vec3(0.8, 0.1, 0), R * Vec3(0.3, 0.9, 0)},
      {R * Vec3(0, 0, 0), R * Vec3(1.2, 0.2, 0), R * Vec3(1.0, 0.7, 0), R * Vec3(-0.1, 0.5, 0)}};
  std::vector<Vec3> pts = {Vec3(0.3, 0.4, 0.5), Vec3(1.5, -0.3, 0.2),  Vec3(0.5, 0.5, 2.0),
                           Vec3(2.0, 0.5, 0.0), Vec3(0.3, 0.2, -0.15), Vec3(-3, 4, 1)};
  for (const auto& v : polys) {
    geom::PanelGeom g = geom::polygon_geometry(v);
    for (Vec3 x : pts) {
      if (&v != &polys[0]) x = R * x;
      Influence e = source_panel_exact(v.data(), static_cast<int>(v.size()), g, x);
      Influence b = brute(v, x, 160);
      EXPECT_NEAR(e.phi, b.phi, 2e-7 * std::abs(b.phi)) << x.transpose();
      EXPECT_LT((e.grad - b.grad).norm(), 2e-6 * b.grad.norm()) << x.transpose();
    }
  }
}

TEST(HessSmith, GradientIsDerivativeOfPotential) {
  std::vector<Vec3> v = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1.2, 0.8, 0), Vec3(0.1, 1, 0)};
  geom::PanelGeom g = geom::polygon_geometry(v);
  for (Vec3 x : {Vec3(0.4, 0.5, 0.05), Vec3(1.6, 0.2, -0.3), Vec3(0.2, 0.1, 0.7)}) {
    Influence f = source_panel_exact(v.data(), 4, g, x);
    const double h = 1e-6;
    for (int a = 0; a < 3; ++a) {
      Vec3 d = Vec3::Zero();
      d[a] = h;
      double fd = (source_panel_exact(v.data(), 4, g, x + d).phi -
                   source_panel_exact(v.data(), 4, g, x - d).phi) /
                  (2 * h);
      EXPECT_NEAR(f.grad[a], fd, 1e-6);
    }
  }
}

TEST(HessSmith, NormalVelocityJumpsByFourPi) {
  std::vector<Vec3> v = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  geom::PanelGeom g = geom::polygon_geometry(v);
  Vec3 c(0.3, 0.6, 0);
  double up = source_panel_exact(v.data(), 4, g, c + Vec3(0, 0, 1e-9)).grad.z();
  double dn = source_panel_exact(v.data(), 4, g, c - Vec3(0, 0, 1e-9)).grad.z();
  double on = source_panel_exact(v.data(), 4, g, c).grad.z();
  EXPECT_NEAR(up, -2 * kPi, 1e-6);
  EXPECT_NEAR(dn, 2 * kPi, 1e-6);
  EXPECT_NEAR(on, -2 * kPi, 1e-6);  // on the plane: the +n side
  // In-plane potential is continuous.
  double p0 = source_panel_exact(v.data(), 4, g, c).phi;
  double p1 = source_panel_exact(v.data(), 4, g, c + Vec3(0, 0, 1e-7)).phi;
  EXPECT_NEAR(p0, p1, 1e-6);
}

TEST(HessSmith, FarFieldSwitchErrorAtDefault) {
  // At the default switch (3 diameters, hydro.far_field_factor) the monopole is within 0.5 %
  // (potential) and 1.5 % (velocity) in the worst of 200 directions (measured 0.39 %, 1.24 %;
  // its effect on the hemisphere's A33 is 0.05 %).
  std::vector<Vec3> v = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  geom::PanelGeom g = geom::polygon_geometry(v);
  double ep = 0, eg = 0;
  for (int k = 0; k < 200; ++k) {
    Vec3 dir = Vec3(std::cos(0.7 * k), std::sin(1.3 * k), std::cos(2.1 * k)).normalized();
    Vec3 x = g.centroid + 3.01 * g.diameter * dir;
    Influence e = source_panel_exact(v.data(), 4, g, x);
    Influence f = source_panel(v.data(), 4, g, x, 3.0);
    ep = std::max(ep, std::abs(f.phi - e.phi) / e.phi);
    eg = std::max(eg, (f.grad - e.grad).norm() / e.grad.norm());
  }
  std::printf("monopole at 3 diameters: max error potential %.3f %%, velocity %.3f %%\n", 100 * ep,
              100 * eg);
  EXPECT_LT(ep, 5e-3);
  EXPECT_LT(eg, 1.5e-2);
}

TEST(HessSmith, FarFieldSwitchError) {
  std::vector<Vec3> v = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  geom::PanelGeom g = geom::polygon_geometry(v);
  // Just beyond the default switch (5 diameters) the monopole is within 0.2 % (potential)
  // and 0.5 % (velocity) in every direction (the quadrupole term, ~ (D / r)^2 / 12).
  for (int k = 0; k < 20; ++k) {
    Vec3 dir = Vec3(std::cos(0.7 * k), std::sin(1.3 * k), std::cos(2.1 * k)).normalized();
    Vec3 x = g.centroid + 5.01 * g.diameter * dir;
    Influence e = source_panel_exact(v.data(), 4, g, x);
    Influence f = source_panel(v.data(), 4, g, x, 5.0);
    EXPECT_NEAR(f.phi, e.phi, 2e-3 * e.phi);
    EXPECT_LT((f.grad - e.grad).norm(), 5e-3 * e.grad.norm());
    EXPECT_NE(f.phi, e.phi);  // the switch did happen
  }
}

TEST(HessSmith, PointSource) {
  Influence p = point_source(Vec3(1, 2, 3), Vec3(1, 2, 5));
  EXPECT_DOUBLE_EQ(p.phi, 0.5);
  EXPECT_NEAR(p.grad.z(), -0.25, 1e-15);
}

TEST(HessSmith, LargePolygonEqualsSumOfItsTriangles) {
  const int n = 90;  // beyond the stack buffer of 64 vertices
  std::vector<Vec3> v;
  for (int i = 0; i < n; ++i)
    v.push_back(Vec3(std::cos(2 * kPi * i / n), 0.7 * std::sin(2 * kPi * i / n), 0));
  geom::PanelGeom g = geom::polygon_geometry(v);
  for (Vec3 x : {Vec3(0.2, 0.1, 0.3), Vec3(1.5, 0.4, -0.2), Vec3(0.1, -0.2, 0.0)}) {
    Influence all = source_panel_exact(v.data(), n, g, x);
    Influence sum;
    for (int i = 1; i + 1 < n; ++i) {
      std::vector<Vec3> t = {v[0], v[i], v[i + 1]};
      Influence f = source_panel_exact(t.data(), 3, geom::polygon_geometry(t), x);
      sum.phi += f.phi;
      sum.grad += f.grad;
    }
    EXPECT_NEAR(all.phi, sum.phi, 1e-9 * std::abs(sum.phi));
    EXPECT_LT((all.grad - sum.grad).norm(), 1e-6 * sum.grad.norm());
  }
}
