// Clipping against planes and the incident wave surface: wetted areas and volumes in closed
// form, crossing points on the surface, closed waterlines.
#include <gtest/gtest.h>

#include <map>

#include "geometry/hull.hpp"
#include "hydro/clip.hpp"
#include "hydro/hydrostatics.hpp"
#include "hydro/util.hpp"
#include "physics/model.hpp"

using namespace bs;
using namespace bs::hydro;

TEST(Clip, BoxCutByPlane) {
  geom::PanelMesh b = test::box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  PlaneLevel L(Vec3(0, 0, 0.3));
  WetSurface w = test::wet_surface(b, Mat3::Identity(), Vec3::Zero(), L);
  // bottom 4 + four sides 2 x 1.3 each.
  EXPECT_NEAR(w.area(), 4 + 4 * 2 * 1.3, 1e-12);
  double len = 0;
  for (auto& s : w.waterline) len += (s[1] - s[0]).norm();
  EXPECT_NEAR(len, 8.0, 1e-12);
  // Fully dry and fully wet.
  EXPECT_EQ(test::wet_surface(b, Mat3::Identity(), Vec3(0, 0, 5), PlaneLevel()).count(), 0);
  EXPECT_NEAR(test::wet_surface(b, Mat3::Identity(), Vec3(0, 0, -5), PlaneLevel()).area(), 24,
              1e-12);
}

TEST(Clip, WaterlineOfTiltedHullIsClosed) {
  geom::PanelMesh h = geom::hemisphere_panels(0.25, 0.1, 16, 9, true);
  Mat3 R = quat_from_euler(0.2, -0.35, 0.1).toRotationMatrix();
  WetSurface w = test::wet_surface(h, R, Vec3(0.1, 0.2, 0.03), PlaneLevel());
  ASSERT_GT(w.waterline.size(), 10u);
  // Every segment end is the start of exactly one other segment; all on z = 0.
  std::map<std::tuple<long, long, long>, int> ends;
  auto key = [](const Vec3& p) {
    return std::tuple{std::lround(p.x() * 1e9), std::lround(p.y() * 1e9), std::lround(p.z() * 1e9)};
  };
  for (auto& s : w.waterline) {
    EXPECT_NEAR(s[0].z(), 0, 1e-14);
    ends[key(s[0])] += 1;
    ends[key(s[1])] -= 1;
  }
  for (auto& [k, c] : ends) EXPECT_EQ(c, 0);
}

TEST(Clip, CrossingPointsLieOnTheWave) {
  WaveSpec ws;
  ws.frequency_hz = 1.2;
  ws.amplitude = 0.05;
  ws.ramp_periods = 0;
  Waves waves(ws);
  const double t = 0.37;
  WaveLevel L(waves, t);
  // Wet area of the box side y = -0.4: int (eta(x) + 0.3) dx, chords converge as O(h^2).
  const int n = 4000;
  double ref = 0;
  for (int i = 0; i < n; ++i) {
    double x = -0.6 + 1.2 * (i + 0.5) / n;
    ref += (waves.elevation(x, -0.4, t) + 0.3) * 1.2 / n;
  }
  double err[2];
  int k = 0;
  for (int sub : {12, 24}) {
    geom::PanelMesh b =
        test::subdivide_quads(test::box(Vec3(-0.6, -0.4, -0.3), Vec3(0.6, 0.4, 0.3)), sub);
    WetSurface w = test::wet_surface(b, Mat3::Identity(), Vec3::Zero(), L);
    ASSERT_GT(w.waterline.size(), 0u);
    for (auto& s : w.waterline)
      for (auto& p : s) EXPECT_NEAR(L(p), 0.0, 1e-11);
    double side = 0;
    for (int j = 0; j < w.count(); ++j)
      if (w.geom[j].normal.y() < -0.999) side += w.geom[j].area;
    err[k++] = std::abs(side - ref) / ref;
  }
  EXPECT_LT(err[1], 1e-3);
  EXPECT_NEAR(err[0] / err[1], 4.0, 0.8);
}
