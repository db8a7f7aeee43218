// Body-exact hydrostatic + Froude-Krylov loads: Archimedes for submerged bodies, and the heave
// force amplitude on the fixed hemisphere in small waves against the linear Froude-Krylov force
// computed independently by axisymmetric quadrature:
//   F3 = rho g A int_0^a exp(-k sqrt(a^2 - r^2)) J0(k r) 2 pi r dr.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/hull.hpp"
#include "hydro/froude_krylov.hpp"
#include "hydro/util.hpp"

using namespace bs;
using namespace bs::hydro;

TEST(FroudeKrylov, ArchimedesSubmergedBox) {
  geom::PanelMesh b = test::box(Vec3(-0.2, -0.1, -0.3), Vec3(0.3, 0.2, 0.1));
  Mat3 R = Eigen::AngleAxisd(0.4, Vec3(1, 1, 0).normalized()).toRotationMatrix();
  Vec3 X(0.5, 0.2, -2.0);
  WetSurface w = test::wet_surface(b, R, X, PlaneLevel());
  PressureLoads L = incident_pressure_loads(w, Waves(), 0, X, IncidentPressureOptions{});
  const double V = 0.5 * 0.3 * 0.4;
  Vec3 c = X + R * Vec3(0.05, 0.05, -0.1);
  EXPECT_LT((L.hydrostatic.head<3>() - Vec3(0, 0, 1000 * 9.81 * V)).norm(), 1e-9);
  Vec3 Mexp = (c - X).cross(Vec3(0, 0, 1000 * 9.81 * V));
  EXPECT_LT((L.hydrostatic.tail<3>() - Mexp).norm(), 1e-9);
}

TEST(FroudeKrylov, HeaveForceOnFixedHemisphere) {
  const double a = 0.25, rho = 1000, g = 9.81, A = 0.001;
  for (double f : {0.6, 0.9, 1.3}) {
    WaveSpec ws;
    ws.frequency_hz = f;
    ws.amplitude = A;
    ws.ramp_periods = 0;
    Waves waves(ws);
    const double k = waves.k();
    // Independent reference by Gauss-Legendre quadrature in r.
    double ref = 0;
    const int n = 400;
    for (int i = 0; i < n; ++i) {
      double r0 = a * i / n, r1 = a * (i + 1) / n;
      for (double s : {-1 / std::sqrt(3.0), 1 / std::sqrt(3.0)}) {
        double r = 0.5 * (r0 + r1) + 0.5 * (r1 - r0) * s;
        ref += 0.5 * (r1 - r0) * std::exp(-k * std::sqrt(a * a - r * r)) *
               std::cyl_bessel_j(0.0, k * r) * 2 * kPi * r;
      }
    }
    ref *= rho * g * A;
    // Body-exact loads over one period: project F3 - static buoyancy on cos and sin.
    geom::PanelMesh h = geom::hemisphere_panels(a, 0.1, 16, 9, true);
    const int nt = 64;
    const double T = waves.period(), Fs = rho * g * 2.0 / 3 * kPi * a * a * a;
    double cc = 0, ss = 0;
    for (int i = 0; i < nt; ++i) {
      double t = T * i / nt;
      WetSurface w = test::wet_surface(h, Mat3::Identity(), Vec3::Zero(), WaveLevel(waves, t));
      PressureLoads L =
          incident_pressure_loads(w, waves, t, Vec3::Zero(), IncidentPressureOptions{});
      double F3 = L.total()(2) - Fs;
      cc += 2.0 / nt * F3 * std::cos(waves.omega() * t);
      ss += 2.0 / nt * F3 * std::sin(waves.omega() * t);
    }
    double amp = std::hypot(cc, ss);
    std::printf("f %.2f Hz ka %.3f: FK heave amplitude %.5f N, linear %.5f N, error %.3f %%\n", f,
                k * a, amp, ref, 100 * (amp / ref - 1));
    EXPECT_NEAR(amp, ref, 0.02 * ref);
    EXPECT_LT(std::abs(ss), 0.01 * ref);  // in phase with the elevation at the centre
    EXPECT_GT(cc, 0.0);                   // upward under a crest
  }
}
