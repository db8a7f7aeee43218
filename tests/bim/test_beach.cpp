// Numerical beach: the heaving hemisphere (coarse grid, ka = 1) radiates an axisymmetric wave;
// over the last period the complex amplitude of eta1 on the rings of the inner region
// (r >= 2 a, inner region one wavelength) is fitted as C_out H0^(1)(k r) + C_in H0^(2)(k r)
// (outgoing + reflected, e^{-i w t}); the reflection coefficient |C_in / C_out| must stay
// below 5 %, and the power the outgoing wave carries must give Hulme's damping (an estimate
// independent of the body force).
#include <gtest/gtest.h>

#include <complex>
#include <cstdio>

#include "bim/forced.hpp"
#include "bim/hulme.hpp"
#include "bim/studies.hpp"
#include "geometry/hull.hpp"

namespace bs::bim {
namespace {

TEST(Beach, ReflectsLittleAndCarriesHulmesDampingPower) {
  StudyConfig c;
  c.radius = 1.0;
  c.radial = 12;
  c.vertical = 6;
  c.nodes_per_wavelength = 12;
  c.inner_radius = 1.0;
  const double ka = 1.0, omega = std::sqrt(ka * c.g), T = 2 * kPi / omega, k = ka;
  BimOptions o = make_options(c, omega);
  geom::PanelMesh hull = geom::hemisphere_panels(1.0, 0.4, c.radial, c.vertical, true);
  WeakScatterer bim(o, Waves(), &hull);
  const double amp = 0.02;
  auto motion = [&](double t) {
    ForcedState m;
    m.body.t = t;
    double rd, rdd;
    const double r = start_ramp(t, 2 * T, &rd, &rdd);
    m.body.x.z() = amp * r * std::sin(omega * t);
    m.body.V.z() = amp * (rd * std::sin(omega * t) + r * omega * std::cos(omega * t));
    return m;
  };
  const int spp = 60;
  ForcedRun run(bim, motion, T / spp);
  const FreeSurfaceGrid& g = bim.grid();
  std::vector<int> rings;
  for (int i = 0; i < g.nx(); ++i) {
    const double r = g.offset(g.index(i, 0)).norm();
    if (r >= 2.0 && r <= g.spec().inner_half) rings.push_back(i);
  }
  ASSERT_GE(rings.size(), 4u);
  const int periods = 8;
  std::vector<std::complex<double>> amp_r(rings.size(), 0.0);
  for (int n = 0; n < periods * spp; ++n) {
    run.step();
    if (n >= (periods - 1) * spp) {
      const double t = run.time();
      const std::complex<double> e = std::polar(1.0, omega * t);  // project on e^{-i w t}
      for (size_t q = 0; q < rings.size(); ++q) {
        double mean = 0;  // ring average (the axisymmetric part)
        for (int j = 0; j < g.ny(); ++j) mean += run.state()(g.index(rings[q], j));
        amp_r[q] += mean / g.ny() * e * (2.0 / spp);
      }
    }
  }
  // Least squares for (C_out, C_in).
  Eigen::MatrixXcd M(rings.size(), 2);
  Eigen::VectorXcd b(rings.size());
  for (size_t q = 0; q < rings.size(); ++q) {
    const double kr = k * g.offset(g.index(rings[q], 0)).norm();
    const double J = std::cyl_bessel_j(0.0, kr), Y = std::cyl_neumann(0.0, kr);
    M(q, 0) = {J, Y};
    M(q, 1) = {J, -Y};
    b(q) = amp_r[q];
  }
  Eigen::VectorXcd C = M.colPivHouseholderQr().solve(b);
  const double R = std::abs(C(1)) / std::abs(C(0));
  const double resid = (M * C - b).norm() / b.norm();
  std::printf(
      "beach: %zu rings in [2 a, %.2f a], |C_out| %.3g, reflection %.2f %%, fit residual "
      "%.2f %%\n",
      rings.size(), g.spec().inner_half, std::abs(C(0)), 100 * R, 100 * resid);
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
