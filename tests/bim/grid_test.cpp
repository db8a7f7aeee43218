// Free-surface grid: symmetric stretched axis, beach damping profile, desingularization law,
// finite-difference derivatives of a quadratic (exact for the three-point formulas) and the
// waterplane mask of a circular waterline.
#include <gtest/gtest.h>

#include "bim/grid.hpp"

namespace bs::bim {
namespace {

GridSpec spec() {
  GridSpec s;
  s.spacing = 0.1;
  s.inner_half = 0.6;
  s.beach_width = 0.5;
  s.stretch = 1.1;
  s.damping_peak = 3.0;
  s.ld = 1.5;
  s.alpha = 0.5;
  s.ref = 2.0;
  return s;
}

TEST(Grid, AxisIsSymmetricUniformInsideAndStretchedInTheBeach) {
  FreeSurfaceGrid g(spec());
  const int n = g.nx();
  ASSERT_EQ(g.ny(), n);
  std::vector<double> a(n);
  for (int i = 0; i < n; ++i) a[i] = g.offset(g.index(i, 0)).x();
  ASSERT_EQ(n % 2, 0);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(a[i], -a[n - 1 - i], 1e-12);
  // Inner spacing.
  EXPECT_NEAR(a[n / 2 + 1] - a[n / 2], 0.1, 1e-12);
  // Beach spacing grows by the ratio.
  const double h1 = a[n - 1] - a[n - 2], h2 = a[n - 2] - a[n - 3];
  EXPECT_NEAR(h1 / h2, 1.1, 1e-9);
  EXPECT_GE(g.outer_radius(), 0.6 + 0.5 - 1e-9);
}

TEST(Grid, DampingIsZeroInsideAndQuadraticInTheBeach) {
  FreeSurfaceGrid g(spec());
  for (int k = 0; k < g.size(); ++k) {
    const double r = g.offset(k).norm();
    double q = std::clamp((r - 0.6) / 0.5, 0.0, 1.0);
    EXPECT_NEAR(g.damping(k), 3.0 * q * q, 1e-12);
    const double ld = 1.5 * 2.0 * std::sqrt(std::sqrt(g.area(k)) / 2.0);
    EXPECT_NEAR(g.desing(k), ld, 1e-12);
  }
}

TEST(Grid, GradientIsExactForQuadraticsWithHoles) {
  FreeSurfaceGrid g(spec());
  std::vector<double> f(g.size());
  for (int k = 0; k < g.size(); ++k) {
    const Vec2 p = g.offset(k);
    f[k] = 1 + 2 * p.x() - 3 * p.y() + 0.5 * p.x() * p.x() + 0.25 * p.y() * p.y();
  }
  std::vector<char> active(g.size(), 1);
  // A hole in the middle: one-sided second-order formulas next to it.
  for (int k = 0; k < g.size(); ++k)
    if (g.offset(k).norm() < 0.22) active[k] = 0;
  std::vector<Vec2> grad;
  g.gradient(f.data(), active, grad);
  for (int k = 0; k < g.size(); ++k) {
    if (!active[k]) continue;
    const Vec2 p = g.offset(k);
    // (This hole leaves every active node two neighbours on at least one side, so all the
    // formulas used are the second-order ones, exact for quadratics.)
    EXPECT_NEAR(grad[k].x(), 2 + p.x(), 1e-9) << k;
    EXPECT_NEAR(grad[k].y(), -3 + 0.5 * p.y(), 1e-9) << k;
  }
}

TEST(Grid, UpwindAdvectionIsExactForQuadraticsAndTakesTheUpwindSide) {
  FreeSurfaceGrid g(spec());
  std::vector<double> f(g.size()), step(g.size());
  for (int k = 0; k < g.size(); ++k) {
    const Vec2 p = g.offset(k);
    f[k] = 1 + 2 * p.x() - 3 * p.y() + 0.5 * p.x() * p.x() + 0.25 * p.y() * p.y();
    step[k] = p.x() > 0.1 ? 1.0 : 0.0;  // a jump between the nodes at x = 0.05 and 0.15
  }
  std::vector<char> active(g.size(), 1);
  for (int k = 0; k < g.size(); ++k)
    if (g.offset(k).norm() < 0.22) active[k] = 0;
  const Vec2 U(0.3, -0.2);
  std::vector<double> adv;
  g.advection(f.data(), active, U, adv);
  // The neighbour of node k one grid line along direction dim towards sign s, if active.
  auto upwind_active = [&](int k, int dim, int s) {
    const int i = g.ix(k) + (dim == 0 ? s : 0), j = g.iy(k) + (dim == 1 ? s : 0);
    return i >= 0 && j >= 0 && i < g.nx() && j < g.ny() && active[g.index(i, j)];
  };
  int exact = 0, dropped = 0;
  for (int k = 0; k < g.size(); ++k) {
    if (!active[k]) continue;
    const Vec2 p = g.offset(k);
    const bool ux = upwind_active(k, 0, 1), uy = upwind_active(k, 1, -1);
    // A direction without an active node upwind (the grid's +x edge, the hole's -y side)
    // contributes nothing; the others are exact for quadratics.
    const double want = (ux ? U.x() * (2 + p.x()) : 0.0) + (uy ? U.y() * (-3 + 0.5 * p.y()) : 0.0);
    EXPECT_NEAR(adv[k], want, 1e-9) << k;
    ++(ux && uy ? exact : dropped);
  }
  EXPECT_GT(exact, 5 * dropped);
  EXPECT_GT(dropped, 0);
  // f_t = U . grad f takes values from the +U side: at the last node before the jump the
  // forward difference (U_x > 0) sees it, the backward one (U_x < 0) does not.
  int k0 = -1;
  for (int k = 0; k < g.size(); ++k)
    if (active[k] && std::abs(g.offset(k).x() - 0.05) < 1e-9 && std::abs(g.offset(k).y()) > 0.5)
      k0 = k;
  ASSERT_GE(k0, 0);
  g.advection(step.data(), active, Vec2(1, 0), adv);
  EXPECT_GT(adv[k0], 1.0);
  const double seen = adv[k0];
  // The biased stencil has one node on the downwind side, with a smaller weight (1/3 of the
  // nearest upwind node's on a uniform axis).
  g.advection(step.data(), active, Vec2(-1, 0), adv);
  EXPECT_LT(std::abs(adv[k0]), 0.5 * seen);
}

TEST(Grid, DerivativeWeightsAreExactForCubicsOnUnevenNodes) {
  const double x[4] = {-0.07, 0.0, 0.05, 0.13};
  for (int at = 0; at < 4; ++at) {
    double w[4];
    lagrange_derivative_weights(x, at, w);
    double d = 0;
    for (int a = 0; a < 4; ++a) d += w[a] * (1 - 2 * x[a] + 3 * x[a] * x[a] - 5 * x[a] * x[a] * x[a]);
    EXPECT_NEAR(d, -2 + 6 * x[at] - 15 * x[at] * x[at], 1e-10) << at;
  }
}

// AB4 on the moving-grid term alone, f_t = U . grad f - nu f (nu: the beach), on the polar grid
// with the body's hole, at a Courant number U dt / h_min = 0.12: inside the stability region of
// AB4 with the upwind-biased stencil (limit 0.22 on a uniform axis), outside it for the fully
// one-sided second-order stencil (limit 0.075; docs/physics.md "Moving-grid term"), which grows
// a noisy field without bound (x 30 every 300 steps here). The boundary closures let noise
// grow transiently (to ~20 x), but not exponentially: the peak over steps 900-1200 stays at
// the peak over 300-600.
TEST(Grid, MovingGridTermIsStableWithAb4AtTwiceTheOneSidedLimit) {
  GridSpec s = spec();
  s.kind = GridKind::Polar;
  s.hole_radius = 0.27;
  s.near_spacing = 0.06;
  s.near_stretch = 1.15;
  s.spacing = 0.08;
  FreeSurfaceGrid g(s);
  const Vec2 U(0.25, 0.1);
  const double dt = 0.12 * g.min_spacing() / U.norm();
  std::vector<char> active(g.size(), 1);
  std::srand(21);
  std::vector<double> f(g.size());
  for (double& v : f) v = std::rand() / static_cast<double>(RAND_MAX) - 0.5;
  std::vector<std::vector<double>> hist;
  double mid = 0, late = 0;
  for (int n = 0; n < 1200; ++n) {
    std::vector<double> r;
    g.advection(f.data(), active, U, r);
    for (int k = 0; k < g.size(); ++k) r[k] -= g.damping(k) * f[k];
    hist.push_back(r);
    if (hist.size() > 4) hist.erase(hist.begin());
    for (int k = 0; k < g.size(); ++k) {
      if (hist.size() < 4) {
        f[k] += dt * r[k];  // start (Euler: three steps only)
      } else {
        f[k] += dt / 24 * (55 * hist[3][k] - 59 * hist[2][k] + 37 * hist[1][k] - 9 * hist[0][k]);
      }
    }
    double peak = 0;
    for (double v : f) peak = std::max(peak, std::abs(v));
    if (n >= 300 && n < 600) mid = std::max(mid, peak);
    if (n >= 900) late = std::max(late, peak);
  }
  EXPECT_LT(late, 1.5 * mid) << "the moving-grid term grows under AB4 (peak " << mid << " -> "
                             << late << ")";
  EXPECT_LT(late, 100.0);
}

TEST(Grid, PolarRingsAndGradient) {
  GridSpec s = spec();
  s.kind = GridKind::Polar;
  s.hole_radius = 0.25;
  s.near_spacing = 0.03;
  s.near_stretch = 1.2;
  FreeSurfaceGrid g(s);
  EXPECT_EQ(g.ny(), static_cast<int>(std::round(2 * kPi * 0.25 / 0.03)));
  EXPECT_NEAR(g.min_spacing(), std::min(0.03, 2 * kPi * 0.25 / g.ny()), 1e-12);
  EXPECT_NEAR(g.offset(0).norm(), 0.25, 1e-12);
  EXPECT_NEAR(g.offset(1).norm() - g.offset(0).norm(), 0.03, 1e-12);
  // Ring areas add up to the annulus (first ring: the strip outside it only).
  double A = 0;
  for (int k = 0; k < g.size(); ++k) A += g.area(k);
  const double r0 = 0.25, r1 = g.outer_radius();
  const double rl = g.offset(g.nx() - 2).norm();
  const double outer_edge = r1 + 0.5 * (r1 - rl);
  EXPECT_NEAR(A, kPi * (outer_edge * outer_edge - r0 * r0), 0.01 * A);
  // Gradient of a smooth field: second-order convergence (errors fall ~4x when the spacings
  // are halved).
  auto grad_error = [](GridSpec sp) {
    FreeSurfaceGrid gg(sp);
    std::vector<double> f(gg.size());
    for (int k = 0; k < gg.size(); ++k) {
      const Vec2 p = gg.offset(k);
      f[k] = std::sin(2 * p.x()) + p.y() * p.y();
    }
    std::vector<char> active(gg.size(), 1);
    std::vector<Vec2> grad;
    gg.gradient(f.data(), active, grad);
    double err = 0;
    for (int k = 0; k < gg.size(); ++k) {
      const Vec2 p = gg.offset(k);
      if (p.norm() > 0.6) continue;
      err = std::max(err, (grad[k] - Vec2(2 * std::cos(2 * p.x()), 2 * p.y())).norm());
    }
    return err;
  };
  const double e1 = grad_error(s);
  GridSpec s2 = s;
  s2.spacing /= 2;
  s2.near_spacing /= 2;
  const double e2 = grad_error(s2);
  EXPECT_LT(e1, 0.03);
  EXPECT_GT(e1 / e2, 3.0) << e1 << " " << e2;
}

TEST(Grid, MaskRemovesTheWaterplaneAndAMargin) {
  FreeSurfaceGrid g(spec());
  std::vector<std::array<Vec3, 2>> wl;
  const Vec2 c(0.03, -0.02);
  const double R = 0.25;
  const int m = 32;
  for (int i = 0; i < m; ++i) {
    const double a0 = 2 * kPi * i / m, a1 = 2 * kPi * (i + 1) / m;
    wl.push_back({Vec3(c.x() + R * std::cos(a0), c.y() + R * std::sin(a0), 0),
                  Vec3(c.x() + R * std::cos(a1), c.y() + R * std::sin(a1), 0)});
  }
  std::vector<char> active;
  const Vec2 centre(0.01, 0.0);
  int n = g.mask(centre, wl, 0.5, active);
  int count = 0;
  for (int k = 0; k < g.size(); ++k) {
    const Vec2 p = centre + g.offset(k);
    const double d = (p - c).norm();
    const double reach = 0.5 * std::sqrt(g.area(k));
    if (d < R * std::cos(kPi / m) - 1e-9) {
      EXPECT_FALSE(active[k]) << "inside " << k;
    }
    if (d > R + reach + 1e-9) {
      EXPECT_TRUE(active[k]) << "outside " << k;
    }
    count += active[k];
  }
  EXPECT_EQ(n, count);
  EXPECT_LT(n, g.size());
}

}  // namespace
}  // namespace bs::bim
