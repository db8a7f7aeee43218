// WeakScatterer bookkeeping: a disturbance far beyond a weak scatterer stops the model with a
// ModelError naming the time, the size, the place and the body tilt (instead of running on into a
// singular influence matrix), while a small disturbance is accepted; the moving grid stays stable
// under a fast drift and a steady drift through calm water takes little resistance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bim/forced.hpp"
#include "bim/studies.hpp"
#include "bim/weak_scatterer.hpp"
#include "core/error.hpp"
#include "geometry/hull.hpp"

namespace bs::bim {
namespace {

TEST(WeakScatterer, BreakdownOfTheFreeSurfaceIsReported) {
  StudyConfig c;
  c.radius = 0.25;
  c.radial = 8;
  c.vertical = 4;
  c.nodes_per_wavelength = 6;
  c.inner_radius = 0.4;
  c.beach_width = 0.5;
  BimOptions o = make_options(c, 2 * kPi * 0.9);
  geom::PanelMesh hull = geom::hemisphere_panels(0.25, 0.1, c.radial, c.vertical, true);
  WeakScatterer bim(o, Waves(), &hull);
  BodyState b;
  b.t = 1.0;
  b.R = Eigen::AngleAxisd(0.5, Vec3::UnitY()).toRotationMatrix();
  std::vector<double> y(bim.state_size(), 0.0);
  bim.update_mask(b);
  EXPECT_NO_THROW(bim.accept(b, y.data()));
  // 0.6 m at one active node next to the body (the reach of this hull is 0.25 m).
  const int n = bim.grid().size();
  int k = 0;
  while (k < n && !bim.active(k)) ++k;
  ASSERT_LT(k, n);
  y[k] = 0.6;
  try {
    bim.accept(b, y.data());
    FAIL() << "no ModelError";
  } catch (const ModelError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t = 1.0"), std::string::npos) << m;
    EXPECT_NE(m.find("0.6"), std::string::npos) << m;
    EXPECT_NE(m.find("tilt 28.6"), std::string::npos) << m;
  }
}

// The moving-grid term at a fast drift: the hull carried down-wave at a constant 0.39 m/s
// (Courant number U dt / h_min = 0.07 on the default near spacing) while pitching 0.3 rad in
// Case I waves, 600 steps. Two ways this broke down at the innermost ring (measured, both
// ModelErrors within 90-300 steps): the downwind one-sided difference on the lee side, where the
// relative flow comes out of the hull (already at 0.22 m/s), and the fully one-sided
// second-order stencil inside, outside AB4's stability region together with the gravity-wave
// modes (limit ~0.045 at omega_max dt = 0.25; the upwind-biased stencil's is ~0.10). The
// disturbance must stay at the size of the incident wave (docs/physics.md "Moving-grid term").
// The coarse grid of the drift tests: 8 x 4 panels on the 0.25 m hull, 10 nodes per wavelength
// at 0.9 Hz, the default spacing next to the hull (a quarter of its radius).
StudyConfig coarse_drift_grid() {
  StudyConfig c;
  c.radius = 0.25;
  c.radial = 8;
  c.vertical = 4;
  c.nodes_per_wavelength = 10;
  c.near_spacing = 0.0625;
  c.inner_radius = 0.5;
  c.beach_width = 0.5;
  return c;
}

TEST(WeakScatterer, FastDriftKeepsTheInnermostNodesStable) {
  const StudyConfig c = coarse_drift_grid();
  const double omega = 2 * kPi * 0.9;
  BimOptions o = make_options(c, omega);
  WaveSpec ws;
  ws.frequency_hz = 0.9;
  ws.amplitude = 0.032;
  ws.ramp_periods = 1.0;
  Waves waves(ws);
  geom::PanelMesh hull = geom::hemisphere_panels(0.25, 0.1, c.radial, c.vertical, true);
  WeakScatterer bim(o, waves, &hull);
  const double dt = 2 * kPi / omega / 100;
  const double cfl = 0.07;
  const double U = cfl * bim.grid().min_spacing() / dt;
  auto motion = [&](double t) {
    ForcedState m;
    m.body.t = t;
    const double s = std::sin(omega * t), co = std::cos(omega * t);
    m.body.x = Vec3(U * t, 0, 0);
    m.body.V = Vec3(U, 0, 0);
    m.body.R = Eigen::AngleAxisd(0.3 * s, Vec3::UnitY()).toRotationMatrix();
    m.body.W = Vec3(0, 0.3 * omega * co, 0);
    m.accel << 0, 0, 0, 0, -0.3 * omega * omega * s, 0;
    return m;
  };
  ForcedRun run(bim, motion, dt);
  double worst = 0;
  const int n = bim.grid().size();
  for (int i = 0; i < 600; ++i) {
    try {
      run.step();
    } catch (const std::exception& e) {
      FAIL() << "step " << i << ", U = " << U << " m/s: " << e.what();
    }
    for (int k = 0; k < n; ++k)
      if (bim.active(k)) worst = std::max(worst, std::abs(run.state()[k]));
  }
  EXPECT_LT(worst, 0.1) << "U = " << U << " m/s, h_min = " << bim.grid().min_spacing() << " m";
}

// A hull carried at a steady speed through calm water makes almost no waves at these Froude
// numbers (U / sqrt(g a) = 0.13) and its double-body flow has no resistance (d'Alembert): the
// mean surge force of its own steady flow must be small. Holding the lee half of the innermost
// ring (where the relative flow leaves the hull) without its radial moving-grid term pinned it
// at eta1 = 0 while the bow ring rose by U . grad Phi / g: a resistance ~ U^2 (11.7 U^2 N on the
// default Case III grid, docs/validation.md). Coarse grid of the test above, 0.2 m/s.
double calm_resistance(bool lee_inflow) {
  const StudyConfig c = coarse_drift_grid();
  const double omega = 2 * kPi * 0.9;
  BimOptions o = make_options(c, omega);
  o.lee_inflow = lee_inflow;
  WaveSpec ws;
  ws.frequency_hz = 0.9;
  ws.amplitude = 0.0;
  Waves waves(ws);
  geom::PanelMesh hull = geom::hemisphere_panels(0.25, 0.1, c.radial, c.vertical, true);
  WeakScatterer bim(o, waves, &hull);
  const double U = 0.2, T_ramp = 1.0;
  auto motion = [&](double t) {
    ForcedState m;
    m.body.t = t;
    // Smooth start: velocity U r(t), position U times the ramp's integral
    // (T (2.5 s^4 - 3 s^5 + s^6) for s = t / T < 1, t - T / 2 after).
    double rd = 0;
    const double r = start_ramp(t, T_ramp, &rd);
    const double s = std::clamp(t / T_ramp, 0.0, 1.0);
    const double travelled =
        t < T_ramp ? T_ramp * (2.5 * std::pow(s, 4) - 3 * std::pow(s, 5) + std::pow(s, 6))
                   : t - T_ramp / 2;
    m.body.V = Vec3(U * r, 0, 0);
    m.body.x = Vec3(U * travelled, 0, 0);
    m.accel << U * rd, 0, 0, 0, 0, 0;
    return m;
  };
  const double dt = 2 * kPi / omega / 100;
  ForcedRun run(bim, motion, dt);
  double sum = 0;
  int n = 0;
  for (int i = 0; i < 400; ++i) {
    run.step();
    if (run.loads_time() > 3.0) {
      sum += run.loads().memory(0);
      ++n;
    }
  }
  return -sum / n;  // resistance: the force against +x
}

TEST(WeakScatterer, SteadyDriftInCalmWaterHasLittleResistance) {
  const double with = calm_resistance(true), without = calm_resistance(false);
  const double q = 0.5 * 1000 * 0.2 * 0.2 * (kPi * 0.25 * 0.25 / 2);  // 1/2 rho U^2 A_p
  // Measured: 0.19 N with the field's radial term, 0.36 N without (0.098 / 0.184 q); the rest
  // is not explained yet (docs/validation.md).
  EXPECT_GT(without, 0.15 * q) << without << " N";
  EXPECT_LT(with, 0.65 * without) << "with " << with << " N, without " << without << " N";
  EXPECT_LT(std::abs(with), 0.12 * q) << with << " N, 1/2 rho U^2 A_p = " << q << " N";
}

}  // namespace
}  // namespace bs::bim
