// Calm-water hydrostatics of the hemisphere hull: C33 = rho g pi a^2 and C55 = M g GM (metacentre
// at the sphere centre), the same stiffness by finite differences of the body-exact restoring
// moment, and the equilibrium draft with its convergence under refinement.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "geometry/hull.hpp"
#include "hydro/froude_krylov.hpp"
#include "hydro/hydrostatics.hpp"
#include "hydro/util.hpp"

using namespace bs;
using namespace bs::hydro;

namespace {
const double a = 0.25, rho = 1000, g = 9.81;
const double M = rho * 2.0 / 3 * kPi * a * a * a;  // Case III: floats to the equator
}  // namespace

TEST(Hydrostatics, HemisphereStiffness) {
  const Vec3 cg(0, 0, -0.05);
  geom::PanelMesh h = geom::hemisphere_panels(a, 0.1, 16, 9, true);
  WetSurface w = test::wet_surface(h, Mat3::Identity(), Vec3::Zero(), PlaneLevel());
  Hydrostatics hs = calm_water_hydrostatics(w, Vec3::Zero(), rho, g, M, cg);
  const double C33 = rho * g * kPi * a * a, C55 = M * g * 0.05;
  std::printf("16x9: V err %.2e, z_B %.5f (exact %.5f), C33 err %.3f %%, C55 err %.3f %%\n",
              hs.volume / (M / rho) - 1, hs.buoyancy_centre.z(), -3 * a / 8,
              100 * (hs.stiffness(2, 2) / C33 - 1), 100 * (hs.stiffness(4, 4) / C55 - 1));
  EXPECT_NEAR(hs.volume, M / rho, 1e-12 * M / rho);
  EXPECT_NEAR(hs.waterplane_area, kPi * a * a, 1e-12);
  EXPECT_NEAR(hs.stiffness(2, 2), C33, 0.01 * C33);
  EXPECT_NEAR(hs.stiffness(4, 4), C55, 0.01 * C55);
  EXPECT_NEAR(hs.stiffness(3, 3), C55, 0.01 * C55);
  EXPECT_NEAR(hs.buoyancy_centre.z(), -3 * a / 8, 0.01 * a);
  EXPECT_LT(std::abs(hs.stiffness(2, 4)), 1e-9 * C33 * a);

  // Independent: derivative of the body-exact hydrostatic + gravity pitch moment.
  auto pitch_moment = [&](double th) {
    Mat3 R = Eigen::AngleAxisd(th, Vec3::UnitY()).toRotationMatrix();
    WetSurface wt = test::wet_surface(h, R, Vec3::Zero(), PlaneLevel());
    IncidentPressureOptions o;
    PressureLoads L = incident_pressure_loads(wt, Waves(), 0, Vec3::Zero(), o);
    Vec3 Fg(0, 0, -M * g);
    return L.hydrostatic(4) + (R * cg).cross(Fg).y();
  };
  const double d = 1e-4;
  double C55fd = -(pitch_moment(d) - pitch_moment(-d)) / (2 * d);
  EXPECT_NEAR(C55fd, C55, 0.01 * C55);
}

TEST(Hydrostatics, EquilibriumDraftAndConvergence) {
  // Equal-volume panelling: waterline at the equator within 1 mm at the default panelling.
  Equilibrium e = equilibrium_heave(geom::hemisphere_panels(a, 0.1, 16, 9, true), Mat3::Identity(),
                                    Vec3::Zero(), rho, M);
  std::printf("equal-volume 16x9: equilibrium heave %.3e m, draft %.5f m\n", e.heave, e.draft);
  EXPECT_LT(std::abs(e.heave), 1e-3);
  // Inscribed panelling: error O(h^2) under refinement (16x9 -> 32x18 -> 64x36).
  double err[3];
  int k = 0;
  for (int s : {1, 2, 4}) {
    err[k] = equilibrium_heave(geom::hemisphere_panels(a, 0.1, 16 * s, 9 * s, false),
                               Mat3::Identity(), Vec3::Zero(), rho, M)
                 .heave;
    std::printf("inscribed %dx%d: equilibrium heave error %.4e m\n", 16 * s, 9 * s, err[k]);
    EXPECT_LT(err[k], 0);  // the inscribed hull is too small: it sinks
    err[k] = -err[k];
    ++k;
  }
  const double p1 = std::log2(err[0] / err[1]), p2 = std::log2(err[1] / err[2]);
  std::printf("observed orders %.3f %.3f\n", p1, p2);
  EXPECT_NEAR(p1, 2.0, 0.15);
  EXPECT_NEAR(p2, 2.0, 0.1);
  EXPECT_LT(err[2], 1e-3);
  // A mass the hull cannot carry is an input error.
  EXPECT_THROW(equilibrium_heave(geom::hemisphere_panels(a, 0.1, 16, 9, true), Mat3::Identity(),
                                 Vec3::Zero(), rho, 100 * M),
               InputError);
}
