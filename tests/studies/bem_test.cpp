// The `bem` database of the floating R = 1 m hemisphere (centre on the calm waterline, topside
// 0.4 R) on a COARSE discretization (unit tier): heave and surge added mass and damping at
// ka = 1 against Hulme (1982), pitch about the centre ~0 (a sphere's pressure passes through its
// centre), the Haskind relation between the excitation and the damping, A(inf), and the
// hydrostatics and mass matrix of the scenario. Measured on this grid (2026-12-25): A33 -0.05 %,
// B33 +1.1 %, A11 +1.0 %, B11 +0.5 %, Haskind +0.4 % (heave) / +0.9 % (surge); the tolerance 3 %.
#include "studies/bem.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bim/hulme.hpp"
#include "core/params.hpp"

namespace bs::studies {
namespace {

Model hemisphere() {
  Scenario p = Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) +
                                   "/assets/scenarios/case3-no-pendulum.toml");
  const double R = 1.0, rho = 1000;
  p.set("hull.radius", R);
  p.set("hull.freeboard", 0.4);
  p.set("hull.mass", rho * 2.0 / 3.0 * kPi * R * R * R);
  p.set("hull.cg", std::vector<double>{0, 0, -0.2});
  p.set("hull.gyration_radii", std::vector<double>{0.4, 0.4, 0.4});
  p.set("hull.radial_sections", std::int64_t(12));
  p.set("hull.vertical_sections", std::int64_t(6));
  p.set("hydro.bim.nodes_per_wavelength", std::int64_t(10));
  p.set("hydro.bim.inner_radius", 0.5);
  p.set("hydro.bim.beach_width", 1.0);
  p.set("hydro.bim.near_spacing", 0.25);
  return Model::build(p, "hemisphere");
}

TEST(Bem, CoarseHemisphereAgainstHulmeAndHaskind) {
  const Model m = hemisphere();
  BemRequest req;
  const double w = std::sqrt(m.gravity / 1.0);  // ka = 1
  req.omega = {w};
  req.modes = {true, false, true, false, true, false};
  req.periods = 6;
  req.fit_periods = 3;
  req.steps_per_period = 60;
  const hydrodb::HydroDatabase db = compute_database(m, req, nullptr);
  const double norm = m.rho * 2.0 / 3.0 * kPi;  // R = 1
  const auto heave = bim::test::hulme().at(1.0), surge = bim::test::hulme_surge().at(1.0);
  const double A33 = db.added_mass[0](2, 2) / norm, B33 = db.damping[0](2, 2) / (norm * w);
  const double A11 = db.added_mass[0](0, 0) / norm, B11 = db.damping[0](0, 0) / (norm * w);
  const double A55 = db.added_mass[0](4, 4) / norm, B55 = db.damping[0](4, 4) / (norm * w);
  std::printf(
      "bem coarse ka 1: A33 %.4f (Hulme %.4f) B33 %.4f (%.4f); A11 %.4f (%.4f) B11 %.4f "
      "(%.4f); pitch A55 %.4f B55 %.4f\n",
      A33, heave.first, B33, heave.second, A11, surge.first, B11, surge.second, A55, B55);
  EXPECT_NEAR(A33, heave.first, 0.03 * heave.first);
  EXPECT_NEAR(B33, heave.second, 0.03 * heave.second);
  EXPECT_NEAR(A11, surge.first, 0.03 * surge.first);
  EXPECT_NEAR(B11, surge.second, 0.03 * surge.second);
  EXPECT_LT(std::abs(A55), 0.05 * A11);
  EXPECT_LT(std::abs(B55), 0.05 * B11);
  // Haskind (deep water): B33 = w^3 |X3|^2 / (2 rho g^3), B11 = w^3 |X1|^2 / (4 rho g^3).
  const double g = m.gravity, X3 = std::abs(db.excitation[0][0](2)),
               X1 = std::abs(db.excitation[0][0](0));
  const double B33h = w * w * w * X3 * X3 / (2 * m.rho * g * g * g) / (norm * w);
  const double B11h = w * w * w * X1 * X1 / (4 * m.rho * g * g * g) / (norm * w);
  std::printf("Haskind: B33 %.4f (radiation %.4f), B11 %.4f (%.4f); X3 phase %.1f deg\n", B33h, B33,
              B11h, B11, std::arg(db.excitation[0][0](2)) / kDegToRad);
  EXPECT_NEAR(B33h, B33, 0.03 * B33);
  EXPECT_NEAR(B11h, B11, 0.03 * B11);
  // The heave exciting force of a wave crest over the centre is upward, near the crest's phase.
  EXPECT_GT(db.excitation[0][0](2).real(), 0);
  // A(inf) of the heaving hemisphere: 0.5 (exact, normalized).
  EXPECT_NEAR(db.added_mass_inf(2, 2) / norm, 0.5, 0.05);
  // Hydrostatics: C33 = rho g pi R^2; the mass matrix's heave entry is the hull's mass.
  EXPECT_NEAR(db.stiffness(2, 2), m.rho * g * kPi, 0.01 * m.rho * g * kPi);
  EXPECT_NEAR(db.mass(2, 2), m.hull.mass, 1e-9);
  EXPECT_NEAR(db.mass(0, 4), m.hull.mass * -0.2, 1e-9);  // M15 = m z_G
}

}  // namespace
}  // namespace bs::studies
