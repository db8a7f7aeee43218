// Numerical beach: the heaving hemisphere (coarse grid, ka = 1) radiates an axisymmetric wave;
// over the last period the complex amplitude of eta1 on the rings of the inner region
// (r >= 2 a, inner region one wavelength) is fitted as C_out H0^(1)(k r) + C_in H0^(2)(k r)
// (outgoing + reflected, e^{-i w t}); the reflection coefficient |C_in / C_out| must stay
// below 5 %, and the power the outgoing wave carries must give Hulme's damping (an estimate
// independent of the body force).
#include <gtest/gtest.h>

#include <complex>
#include <cstdio>

#include "bim/hulme.hpp"
#include "bim/studies.hpp"

namespace bs::bim {
namespace {

TEST(Beach, ReflectsLittleAndCarriesHulmesDampingPower) {
  StudyConfig c;
  c.radius = 1.0;
  c.radial = 12;
  c.vertical = 6;
  c.nodes_per_wavelength = 12;
  c.inner_radius = 1.0;
  c.steps_per_period = 60;
  c.periods = 8;
  const double ka = 1.0;
  // The `beach` command's run: 8 periods at T/60, the last one projected.
  const BeachRings b = run_beach(c, ka, 0.02);
  const double omega = b.omega, k = b.k, amp = b.amplitude;
  ASSERT_GE(b.radius.size(), 4u);
  // Least squares for (C_out, C_in).
  const size_t n = b.radius.size();
  Eigen::MatrixXcd M(n, 2);
  Eigen::VectorXcd rhs(n);
  for (size_t q = 0; q < n; ++q) {
    const double kr = k * b.radius[q];
    const double J = std::cyl_bessel_j(0.0, kr), Y = std::cyl_neumann(0.0, kr);
    M(q, 0) = {J, Y};
    M(q, 1) = {J, -Y};
    rhs(q) = b.ring_amplitude[q];
  }
  Eigen::VectorXcd C = M.colPivHouseholderQr().solve(rhs);
  const double R = std::abs(C(1)) / std::abs(C(0));
  const double resid = (M * C - rhs).norm() / rhs.norm();
  std::printf(
      "beach: %zu rings in [2 a, %.2f a], |C_out| %.3g, reflection %.2f %%, fit residual "
      "%.2f %%\n",
      n, b.radius.back(), std::abs(C(0)), 100 * R, 100 * resid);
  EXPECT_LT(R, 0.05);
  // The outgoing wave also carries the radiated power, P = 2 rho g |C_out|^2 c_g / k
  // (|H0(kr)|^2 -> 2 / (pi k r) on a circle of length 2 pi r), so the damping of the body follows
  // from the wave alone: B = 2 P / (w^2 X^2), against Hulme's B at ka = 1 (coarse grid: 10 %).
  const double cg = c.g / (2 * omega);
  const double P = 2 * c.rho * c.g * std::norm(C(0)) * cg / k;
  const double B = 2 * P / (omega * omega * amp * amp) / (c.rho * 2.0 / 3.0 * kPi * omega);
  const double B_hulme = test::hulme().at(ka).second;
  std::printf("beach: damping from the radiated wave %.4f (Hulme %.4f, %+.1f %%)\n", B, B_hulme,
              100 * (B / B_hulme - 1));
  EXPECT_NEAR(B, B_hulme, 0.10 * B_hulme);
}

}  // namespace
}  // namespace bs::bim
