// Radiation and diffraction of the floating hemisphere on a COARSE discretization (unit tier):
// heave added mass and damping at ka = 1 against Hulme (1982, the CSV in the reference folder),
// the impulsive (infinite-frequency) added mass against the exact 0.5, and the Haskind
// relation between the diffraction exciting force and the radiation damping computed by the
// same code. The coarse tolerances here are wider than the (5 % / 10 %), which the
// full-resolution versions in validate/ check; docs/validation.md lists both measurements.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "bim/hulme.hpp"
#include "bim/studies.hpp"
#include "core/error.hpp"

namespace bs::bim {
namespace {

using test::hulme;

StudyConfig coarse() {
  StudyConfig c;
  c.radius = 1.0;
  c.freeboard = 0.4;
  c.radial = 12;
  c.vertical = 6;
  c.nodes_per_wavelength = 10;
  c.inner_radius = 0.5;
  c.beach_width = 1.0;
  c.near_spacing = 0.25;
  c.periods = 6;
  c.fit_periods = 3;
  c.steps_per_period = 60;
  return c;
}

TEST(Radiation, CoarseHeaveAgainstHulmeAndHaskind) {
  auto h = hulme();
  ASSERT_TRUE(h.count(1.0));
  const double A_ref = h[1.0].first, B_ref = h[1.0].second;
  StudyConfig c = coarse();
  RadiationResult r = run_radiation(c, "heave", 1.0, 0.02);
  std::printf(
      "coarse heave ka 1: A %.4f (Hulme %.4f, %+.1f %%), B %.4f (Hulme %.4f, %+.1f %%), "
      "A_inf %.4f (exact 0.5), N %d, %.1f s\n",
      r.added_mass, A_ref, 100 * (r.added_mass / A_ref - 1), r.damping, B_ref,
      100 * (r.damping / B_ref - 1), r.added_mass_inf, r.unknowns, r.wall_s);
  EXPECT_NEAR(r.added_mass, A_ref, 0.15 * A_ref);
  EXPECT_NEAR(r.damping, B_ref, 0.15 * B_ref);
  EXPECT_NEAR(r.added_mass_inf, 0.5, 0.05);

  DiffractionResult d = run_diffraction(c, 1.0, 0.01);
  const double rho = c.rho, g = c.g, w = d.omega;
  const double B_haskind = w * w * w * d.heave_amp * d.heave_amp / (2 * rho * g * g * g);
  const double norm = rho * 2.0 / 3.0 * kPi * w;
  std::printf(
      "coarse diffraction ka 1: |X3| %.1f N/m (FK alone %.1f), phase %.1f deg; Haskind "
      "B %.4f vs radiation B %.4f (%+.1f %%)\n",
      d.heave_amp, d.heave_fk_amp, d.heave_phase_deg, B_haskind / norm, r.damping,
      100 * (B_haskind / norm / r.damping - 1));
  EXPECT_NEAR(B_haskind / norm, r.damping, 0.10 * r.damping);
}

// Mean drift force on the fixed hemisphere: the near-field pressure integral the model applies,
// with the two quadratic terms the weak-scatterer pressure leaves out (waterline band of the
// disturbance, -rho/2 |grad phi_1|^2), against the far-field momentum flux through a control
// circle of the same solution (Maruo). The two are independent evaluations of one quantity; the
// full-resolution table over ka is in docs/validation.md.
TEST(Diffraction, CoarseMeanDriftNearFieldMatchesFarField) {
  StudyConfig c = coarse();
  c.inner_radius = 0.6;
  c.far_field_radius = 3.0;
  const double a = 0.01;
  DiffractionResult d = run_diffraction(c, 1.0, a);
  const double scale = c.rho * c.g * a * a * c.radius;  // F / (rho g a^2 R)
  const double near = d.mean_force / scale;
  const double quad = (d.mean_waterline + d.mean_velocity_squared) / scale;
  const double far = d.mean_far_field / scale;
  std::printf(
      "coarse drift ka 1: near %.4f, + waterline and |grad phi|^2 %.4f = %.4f, far field %.4f "
      "(%+.1f %%), %.1f s\n",
      near, quad, near + quad, far, 100 * ((near + quad) / far - 1), d.wall_s);
  ASSERT_GT(far, 0.1);  // down-wave (0.49 on the finer grid of docs/validation.md)
  EXPECT_NEAR(near + quad, far, 0.10 * far);
}

}  // namespace
}  // namespace bs::bim

namespace bs::bim {
namespace {

// The far-field probe's control circle must stay in the undamped inner region: a circle that
// reaches the numerical beach measured -12 / -44 / -96 % of the drift force at ka 1 / 1.5 / 2
// (radius 4 R); such a radius is refused with the largest valid one named.
TEST(Diffraction, FarFieldCircleOnTheBeachIsRefused) {
  StudyConfig c;  // the commands' defaults: 30 nodes per wavelength, inner region 0.6 wavelengths
  c.far_field_radius = 4.0;
  for (double ka : {1.0, 1.5, 2.0}) {
    const double omega = std::sqrt(ka * c.g / c.radius);
    try {
      make_options(c, omega);
      ADD_FAILURE() << "ka " << ka << ": a 4 R circle was accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("hydro.bim.far_field_radius"), std::string::npos) << m;
      EXPECT_NE(m.find("largest valid radius"), std::string::npos) << m;
    }
  }
  // Inside the inner region (ka 1: undamped out to 0.6 x 2 pi = 3.77 m) it is kept.
  c.far_field_radius = 3.0;
  EXPECT_EQ(make_options(c, std::sqrt(c.g / c.radius)).far_field_radius, 3.0);
}

}  // namespace
}  // namespace bs::bim
