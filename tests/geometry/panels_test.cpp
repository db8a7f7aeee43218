// Panel geometry, quadrature, mesh checks and the procedural hull panelling, against closed-form
// areas, moments and volumes.
#include "geometry/panels.hpp"

#include <gtest/gtest.h>

#include "geometry/hull.hpp"
#include "hydro/util.hpp"

using namespace bs;
using namespace bs::hydro;

TEST(Panels, GeometryOfTiltedRectangle) {
  // 2 x 1 rectangle in the plane x + z = 0 tilted 45 degrees.
  Mat3 R = Eigen::AngleAxisd(kPi / 4, Vec3::UnitY()).toRotationMatrix();
  std::vector<Vec3> v = {R * Vec3(0, 0, 0), R * Vec3(2, 0, 0), R * Vec3(2, 1, 0),
                         R * Vec3(0, 1, 0)};
  geom::PanelGeom g = geom::polygon_geometry(v);
  EXPECT_NEAR(g.area, 2.0, 1e-14);
  EXPECT_LT((g.normal - R * Vec3::UnitZ()).norm(), 1e-14);
  EXPECT_LT((g.centroid - R * Vec3(1, 0.5, 0)).norm(), 1e-14);
  EXPECT_NEAR(g.diameter, std::sqrt(5.0), 1e-14);
}

TEST(Panels, QuadratureDegrees) {
  // Unit square [0,1]^2 at z = 0: int x^2 = 1/3, int x^2 y^2 = 1/9, int x^4 y = 1/10.
  std::vector<Vec3> sq = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  auto integrate = [&](int deg, auto f) {
    std::vector<geom::QuadPoint> q;
    geom::polygon_quadrature(sq.data(), 4, deg, q);
    double s = 0;
    for (auto& p : q) s += p.w * f(p.x);
    return s;
  };
  EXPECT_NEAR(integrate(1, [](const Vec3& x) { return x.x() + 2 * x.y(); }), 1.5, 1e-14);
  EXPECT_NEAR(integrate(2, [](const Vec3& x) { return x.x() * x.x(); }), 1.0 / 3, 1e-14);
  EXPECT_GT(std::abs(integrate(1, [](const Vec3& x) { return x.x() * x.x(); }) - 1.0 / 3), 1e-3);
  EXPECT_NEAR(integrate(5, [](const Vec3& x) { return x.x() * x.x() * x.y() * x.y(); }), 1.0 / 9,
              1e-14);
  EXPECT_NEAR(integrate(5, [](const Vec3& x) { return std::pow(x.x(), 4) * x.y(); }), 0.1, 1e-14);
}

TEST(Panels, BoxVolumeAndChecks) {
  geom::PanelMesh b = test::box(Vec3(-1, -2, -3), Vec3(2, 1, 1));
  geom::VolumeProps p = geom::volume_properties(b);
  EXPECT_NEAR(p.volume, 3 * 3 * 4, 1e-12);
  EXPECT_LT((p.centroid - Vec3(0.5, -0.5, -1)).norm(), 1e-12);
  EXPECT_NEAR(p.surface_area, 2 * (9 + 12 + 12), 1e-12);
  EXPECT_TRUE(geom::check_mesh(b).ok());
  EXPECT_FALSE(geom::check_mesh(b).inward);

  geom::PanelMesh open = b;
  open.faces.pop_back();
  geom::MeshCheck c = geom::check_mesh(open);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.errors[0].find("not closed"), std::string::npos) << c.errors[0];

  geom::PanelMesh flip1 = b;
  std::reverse(flip1.faces[2].begin(), flip1.faces[2].end());
  c = geom::check_mesh(flip1);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.errors[0].find("inconsistently oriented"), std::string::npos) << c.errors[0];
  EXPECT_NE(c.errors[0].find("2"), std::string::npos);

  geom::PanelMesh degen = b;
  degen.faces.push_back({0, 1, 1});
  c = geom::check_mesh(degen);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.degenerate_faces, 1);
  EXPECT_NE(c.errors[0].find("degenerate faces"), std::string::npos);
  EXPECT_NE(c.errors[0].find("6"), std::string::npos);

  geom::PanelMesh inward = b;
  geom::flip_faces(inward);
  c = geom::check_mesh(inward);
  EXPECT_TRUE(c.ok());
  EXPECT_TRUE(c.inward);
}

TEST(Panels, ProceduralHullIsClosedAndOutward) {
  for (bool ev : {false, true})
    for (auto [nr, nv] : {std::pair{16, 9}, std::pair{7, 3}, std::pair{40, 20}}) {
      geom::PanelMesh h = geom::hemisphere_panels(0.25, 0.1, nr, nv, ev);
      geom::MeshCheck c = geom::check_mesh(h);
      EXPECT_TRUE(c.ok()) << (c.errors.empty() ? "" : c.errors[0]);
      EXPECT_FALSE(c.inward);
      EXPECT_LT(c.max_nonplanarity, 1e-12);
      // Closed volume: hemisphere + cylinder (exact for equal-volume, short for inscribed).
      const double exact = 2.0 / 3 * kPi * std::pow(0.25, 3) + kPi * 0.0625 * 0.1;
      double v = geom::volume_properties(h).volume;
      if (ev)
        EXPECT_NEAR(v, exact, 1e-12 * exact);
      else
        EXPECT_LT(v, exact);
    }
  geom::PanelMesh lid = geom::hemisphere_panels(0.25, 0.0, 16, 9, true);
  EXPECT_TRUE(geom::check_mesh(lid).ok());
  EXPECT_NEAR(geom::volume_properties(lid).volume, 2.0 / 3 * kPi * std::pow(0.25, 3), 1e-14);
}

TEST(Panels, UvSphereVolumeConverges) {
  double e1 = 4.0 / 3 * kPi - geom::volume_properties(geom::make_uv_sphere(1, 16, 8)).volume;
  double e2 = 4.0 / 3 * kPi - geom::volume_properties(geom::make_uv_sphere(1, 32, 16)).volume;
  EXPECT_GT(e1, 0);
  EXPECT_NEAR(e1 / e2, 4.0, 0.2);  // O(h^2)
}
