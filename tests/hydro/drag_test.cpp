// Viscous drag: projected areas of the wet hemisphere bowl (pi a^2 vertically, pi a^2 / 2
// horizontally) and the force and moment formulas evaluated by hand.
#include <gtest/gtest.h>

#include "geometry/hull.hpp"
#include "hydro/drag.hpp"
#include "hydro/util.hpp"

using namespace bs;
using namespace bs::hydro;

TEST(Drag, ProjectedAreaOfWetHemisphere) {
  const double a = 0.25;
  WetSurface w = test::wet_surface(geom::hemisphere_panels(a, 0.1, 32, 18, true), Mat3::Identity(),
                                   Vec3::Zero(), PlaneLevel());
  EXPECT_NEAR(projected_area(w, Vec3::UnitZ()), kPi * a * a, 1e-9);
  EXPECT_NEAR(projected_area(w, -Vec3::UnitZ()), kPi * a * a, 1e-9);
  EXPECT_NEAR(projected_area(w, Vec3::UnitX()), 0.5 * kPi * a * a, 0.01 * kPi * a * a);
  EXPECT_NEAR(projected_area(w, Vec3(1, 1, 0).normalized()), 0.5 * kPi * a * a, 0.01 * kPi * a * a);
  geom::PanelMesh b = test::box(Vec3(-1, -2, -3), Vec3(1, 2, 3));
  EXPECT_NEAR(projected_area(test::all_panels(b), Vec3(1, 0, 0)), 24, 1e-12);
}

TEST(Drag, ForceAndMoment) {
  const double a = 0.25, rho = 1000;
  WetSurface w = test::wet_surface(geom::hemisphere_panels(a, 0.1, 16, 9, true), Mat3::Identity(),
                                   Vec3::Zero(), PlaneLevel());
  DragOptions o;
  // Heave down at 0.3 m/s, no rotation: F = +1/2 rho Cd pi a^2 U^2 (up), no moment.
  DragResult r = viscous_drag(w, Vec3::Zero(), Vec3(0, 0, -0.3), Vec3::Zero(), nullptr, 0, o);
  EXPECT_NEAR(r.wrench(2), 0.5 * rho * 0.5 * kPi * a * a * 0.09, 1e-9);
  EXPECT_LT(r.wrench.tail<3>().norm(), 1e-12);
  // Pure pitch rate q about the origin: the wetted centroid (below the origin) moves in +x,
  // so the drag pushes -x there and the moment opposes q; plus the rotational term.
  const double q = 2.0;
  r = viscous_drag(w, Vec3::Zero(), Vec3::Zero(), Vec3(0, q, 0), nullptr, 0, o);
  const double zc = r.centroid.z();
  EXPECT_LT(zc, -0.1);
  const double u = -q * zc;  // (w x c).x = q c_z ... sign: (0,q,0) x (0,0,zc) = (q zc, 0, 0)
  EXPECT_NEAR(r.relative_velocity.x(), q * zc, 1e-12);
  const double Ap = projected_area(w, Vec3(-1, 0, 0));
  double Fx = -0.5 * rho * 0.5 * Ap * u * (q * zc);
  EXPECT_NEAR(r.wrench(0), Fx, 1e-9);
  double Rw5 = std::pow(w.area() / (2 * kPi), 2.5);
  double My = zc * Fx - 0.5 * rho * 0.016 * Rw5 * q * q;
  EXPECT_NEAR(r.wrench(4), My, 1e-9);
  EXPECT_LT(r.wrench(4), 0);
}

// The normal form on the wet hemisphere bowl: a zero-mean oscillation of surge and heave in phase
// (the relative motion of a hull near its pitch resonance) takes no mean force, where the panel
// form's front-panel rule rectifies it into a mean surge force (of the order of
// 1/4 rho Cd pi a^2 a_x a_z); the bowl translating in surge takes the panel form's drag; a sphere
// turning about its centre takes none.
TEST(Drag, NormalFormHasNoMeanForceFromAZeroMeanOscillation) {
  const double a = 0.25;
  WetSurface w = test::wet_surface(geom::hemisphere_panels(a, 0.1, 32, 18, true), Mat3::Identity(),
                                   Vec3::Zero(), PlaneLevel());
  DragOptions normal, panel;
  normal.model = DragModel::Normal;
  panel.model = DragModel::Panel;
  normal.c_rot = panel.c_rot = 0;
  const Vec3 amp(0.2, 0, 0.15);  // m/s, in phase
  Vec3 mean_normal = Vec3::Zero(), mean_panel = Vec3::Zero();
  const int n = 400;
  double peak = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3 v = amp * std::sin(2 * kPi * (i + 0.5) / n);
    const Vec6 fn = viscous_drag(w, Vec3::Zero(), v, Vec3::Zero(), nullptr, 0, normal).wrench;
    mean_normal += fn.head<3>() / n;
    mean_panel +=
        viscous_drag(w, Vec3::Zero(), v, Vec3::Zero(), nullptr, 0, panel).wrench.head<3>() / n;
    peak = std::max(peak, fn.head<3>().norm());
  }
  std::printf("mean force of the oscillation: normal %.2e N, panel (%.4f, %.4f) N, peak %.3f N\n",
              mean_normal.norm(), mean_panel.x(), mean_panel.z(), peak);
  EXPECT_LT(mean_normal.norm(), 1e-9 * peak);
  EXPECT_GT(std::abs(mean_panel.x()), 0.05 * peak);  // the artefact the normal form removes
  // The bowl in surge: sum |n.e|^3 A = pi a^2 / 2, the panel form's front area (on flat faces
  // the normal form counts the back face too: twice the panel form on a box).
  const WetSurface& s = w;
  const Vec3 U(0.3, 0, 0);
  const double f_normal =
      viscous_drag(s, Vec3::Zero(), U, Vec3::Zero(), nullptr, 0, normal).wrench(0);
  const double f_panel =
      viscous_drag(s, Vec3::Zero(), U, Vec3::Zero(), nullptr, 0, panel).wrench(0);
  EXPECT_NEAR(f_normal, f_panel, 0.03 * std::abs(f_panel));
  EXPECT_LT(f_normal, 0);
  // Turning about its centre: the panels move tangentially.
  const Vec6 turn =
      viscous_drag(w, Vec3::Zero(), Vec3::Zero(), Vec3(0, 2, 0), nullptr, 0, normal).wrench;
  EXPECT_LT(turn.norm(), 0.02 * std::abs(f_panel));
}
