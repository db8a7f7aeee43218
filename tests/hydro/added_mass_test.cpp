// Infinite-frequency added mass from source panels: sphere in unbounded fluid (0.5 rho V), the
// floating hemisphere with the negative image (0.5 rho 2/3 pi a^3: Hulme's ka -> inf limit),
// convergence, symmetry, invariance under translation and yaw.
#include <gtest/gtest.h>

#include "geometry/hull.hpp"
#include "hydro/added_mass.hpp"
#include "hydro/util.hpp"
#include "physics/model.hpp"

using namespace bs;
using namespace bs::hydro;

TEST(AddedMass, SphereInUnboundedFluid) {
  // A uv sphere has its vertices on the sphere (inscribed panels): the flat panels' areas fall
  // short by O(h^2), so the error is second order and largest at coarse panelling.
  const double a = 0.5, rho = 1000;
  const double ref = 0.5 * rho * 4.0 / 3 * kPi * a * a * a;
  double e24 = 0;
  for (auto [nphi, nth] : {std::pair{24, 12}, std::pair{48, 24}}) {
    geom::PanelMesh m = geom::make_uv_sphere(a, nphi, nth, Vec3(0.1, -0.2, 0.3));
    const CurvedHull ch = make_curved_hull(m);
    WetSurface w = test::all_panels(m);
    CurvedWet cw;
    cw.build(w, ch, Mat3::Identity(), Vec3::Zero());
    InfluenceOptions o;
    o.curved = &cw;
    AddedMassResult r = added_mass(w, Vec3(0.1, -0.2, 0.3), rho, o);
    double err = std::abs(r.matrix(0, 0) - ref) / ref;
    std::printf("sphere %dx%d: A11 %.5f A33 %.5f x 0.5 rho V, asymmetry %.2e\n", nphi, nth,
                r.matrix(0, 0) / ref * 0.5, r.matrix(2, 2) / ref * 0.5, r.asymmetry);
    if (nphi == 24) {
      e24 = err;
      continue;
    }
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.matrix(i, i), ref, 0.01 * ref) << i;
    EXPECT_LT((r.matrix.bottomRightCorner<3, 3>().norm()), 1e-3 * ref * a * a);
    EXPECT_LT(r.asymmetry, 0.01);
    EXPECT_LT(err, 0.4 * e24);  // second order: 1/4 expected
  }
}

namespace {
Mat6 hemisphere_added_mass(int nr, int nv, const Vec3& X, double yaw, double* asym = nullptr,
                           bool equal_volume = true) {
  geom::PanelMesh h = geom::hemisphere_panels(0.25, 0.1, nr, nv, equal_volume);
  const CurvedHull ch = make_curved_hull(h);
  Mat3 R = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  WetSurface w = test::wet_surface(h, R, X, PlaneLevel());
  CurvedWet cw;
  cw.build(w, ch, R, X);
  InfluenceOptions o;
  o.image = true;
  o.curved = &cw;
  AddedMassResult r = added_mass(w, X, 1000, o);
  if (asym) *asym = r.asymmetry;
  return to_body_axes(r.matrix, R);
}
}  // namespace

TEST(AddedMass, FloatingHemisphereHeave) {
  const double ref = 0.5 * 1000 * 2.0 / 3 * kPi * std::pow(0.25, 3);
  double asym = 0;
  Mat6 A = hemisphere_added_mass(16, 9, Vec3::Zero(), 0, &asym);
  double e16 = std::abs(A(2, 2) - ref) / ref;
  std::printf("hemisphere 16x9: A33 = %.4f (x rho 2/3 pi a^3), error %.3f %%, asymmetry %.2e\n",
              0.5 * A(2, 2) / ref, 100 * e16, asym);
  std::printf("  A11 = %.4f, A15 = %.4e (x rho 2/3 pi a^3 [a])\n", 0.5 * A(0, 0) / ref,
              0.5 * A(0, 4) / ref / 0.25);
  // Measured -0.20 % at 16 x 9 with the curved-panel corrections (+2.35 % with flat neighbours,
  // +6.8 % with no curvature term at all); docs/validation.md.
  EXPECT_LT(e16, 0.02);
  EXPECT_LT(asym, 0.01);
  Mat6 A2 = hemisphere_added_mass(32, 18, Vec3::Zero(), 0);
  Mat6 A4 = hemisphere_added_mass(64, 36, Vec3::Zero(), 0);
  double e32 = std::abs(A2(2, 2) - ref) / ref, e64 = std::abs(A4(2, 2) - ref) / ref;
  std::printf("hemisphere 32x18: A33 error %.3f %%, 64x36: %.3f %%, orders %.2f %.2f\n", 100 * e32,
              100 * e64, std::log2(e16 / e32), std::log2(e32 / e64));
  EXPECT_LT(e32, e16);
  EXPECT_LT(e64, e32);
  EXPECT_LT(e64, 0.001);
  // Inscribed panels (vertices on the sphere, flat areas short by O(h^2)): clean second order.
  double ei[3];
  for (int k = 0; k < 3; ++k) {
    const int n = 16 << k;
    Mat6 Ai = hemisphere_added_mass(n, (n * 9) / 16, Vec3::Zero(), 0, nullptr, false);
    ei[k] = std::abs(Ai(2, 2) - ref) / ref;
  }
  std::printf("inscribed 16x9/32x18/64x36: %.3f/%.3f/%.3f %%, orders %.2f %.2f\n", 100 * ei[0],
              100 * ei[1], 100 * ei[2], std::log2(ei[0] / ei[1]), std::log2(ei[1] / ei[2]));
  EXPECT_GT(std::log2(ei[0] / ei[1]), 1.6);
  EXPECT_GT(std::log2(ei[1] / ei[2]), 1.6);
  // Symmetry of the hull: surge = sway, no heave coupling, pitch about the centre ~ 0.
  EXPECT_NEAR(A(0, 0), A(1, 1), 1e-3 * A(0, 0));
  EXPECT_LT(std::abs(A(0, 2)), 1e-6 * ref);
  EXPECT_LT(std::abs(A(4, 4)), 1e-3 * ref * 0.0625);
}

TEST(AddedMass, IndependentOfPositionAndYaw) {
  Mat6 A0 = hemisphere_added_mass(16, 9, Vec3::Zero(), 0);
  Mat6 A1 = hemisphere_added_mass(16, 9, Vec3(3.7, -1.2, 0), 0.61);
  EXPECT_LT((A1 - A0).norm(), 1e-9 * A0.norm());
}
