// The shipped database of the Case III hull (assets/databases/case3-hull.h5, made by `buoyscope
// bem assets/scenarios/case3-no-pendulum.toml --omega 3:11.25:12 --periods 6 --axisymmetric` at
// the default discretization): regenerated here at one of its frequencies on a coarse grid, the
// coefficients agree; its undamped heave and pitch frequencies agree with the weak-scatterer's
// own free decay (1.024 / 0.792 Hz: tests/bim/validate, ValidateBim.CaseIIIDecayFrequencies, the
// coupled time-domain model, an independent use of the same BIM); K(t) reproduces B(w).
#include <gtest/gtest.h>

#include <cmath>

#include "core/params.hpp"
#include "hydrodb/bemio_h5.hpp"
#include "studies/bem.hpp"

namespace bs::studies {
namespace {

const std::string kRoot = BUOYSCOPE_SOURCE_DIR;

TEST(ShippedDatabase, NaturalFrequenciesMatchTheWeakScattererDecay) {
  const hydrodb::HydroDatabase db = hydrodb::read_bemio(kRoot + "/assets/databases/case3-hull.h5");
  const double heave = hydrodb::natural_frequency(db, 2) / (2 * kPi);
  const double pitch = hydrodb::natural_frequency(db, 4) / (2 * kPi);
  std::printf("shipped database: heave %.4f Hz (decay 1.024), pitch %.4f Hz (decay 0.792)\n", heave,
              pitch);
  EXPECT_NEAR(heave, 1.024, 0.01 * 1.024);
  EXPECT_NEAR(pitch, 0.792, 0.01 * 0.792);
  const hydrodb::IrfCheck k = hydrodb::check_impulse_response(db);
  std::printf("K(t) back to B(w): %.2f %%\n", 100 * k.max_relative_error);
  EXPECT_LT(k.max_relative_error, 0.02);
  ASSERT_FALSE(db.drift_free_near.empty());
}

// Maruo: the mean force along the waves on a free body that dissipates nothing is >= 0 (the far
// field's momentum flux). The file made before `bem`'s free-body impulsive force was put in
// Kirchhoff's body-axes form had -434 N/m^2 at the 5.25 rad/s pitch resonance. Also: the
// Froude-Krylov part of the drift, which cummins "wave" and froude-krylov take out, is there.
TEST(ShippedDatabase, FreeBodyDriftIsDownWaveAtEveryFrequency) {
  const hydrodb::HydroDatabase db = hydrodb::read_bemio(kRoot + "/assets/databases/case3-hull.h5");
  ASSERT_FALSE(db.drift_free_near.empty());
  ASSERT_EQ(db.drift_free_fk.size(), db.drift_free_near.size());
  const double peak = [&] {
    double m = 0;
    for (const Vec6& c : db.drift_free_near[0]) m = std::max(m, c(0));
    return m;
  }();
  for (int k = 0; k < db.nw(); ++k) {
    std::printf("w %.2f rad/s: free-body drift %.1f N/m^2 (Froude-Krylov part %.1f)\n",
                db.omega[k], db.drift_free_near[0][k](0), db.drift_free_fk[0][k](0));
    // >= 0 to 0.1 % of the peak (the longest waves' coefficient is ~0 and may round below it)
    EXPECT_GT(db.drift_free_near[0][k](0), -1e-3 * peak) << "w " << db.omega[k];
  }
}

TEST(ShippedDatabase, RegeneratedCoarseAgrees) {
  const hydrodb::HydroDatabase db = hydrodb::read_bemio(kRoot + "/assets/databases/case3-hull.h5");
  const std::string path = kRoot + "/assets/scenarios/case3-no-pendulum.toml";
  Scenario p = Scenario::load_file(path);
  p.set("hydro.bim.nodes_per_wavelength", std::int64_t(12));
  p.set("hydro.bim.inner_radius", 0.5);
  p.set("hydro.bim.beach_width", 1.0);
  const Model m = Model::build(p, path);
  BemRequest req;
  const int k = 3;  // 5.25 rad/s, near the pitch resonance
  req.omega = {db.omega[k]};
  req.axisymmetric = true;
  req.free_drift = false;
  req.periods = 6;
  req.steps_per_period = 60;
  const hydrodb::HydroDatabase c = compute_database(m, req, nullptr);
  auto rel = [](double a, double b) { return std::abs(a / b - 1); };
  std::printf(
      "coarse vs shipped at %.2f rad/s: A11 %.3f / %.3f, A33 %.3f / %.3f, B11 %.3f / %.3f, "
      "B33 %.3f / %.3f, |X1| %.2f / %.2f, |X3| %.2f / %.2f, |X5| %.3f / %.3f\n",
      db.omega[k], c.added_mass[0](0, 0), db.added_mass[k](0, 0), c.added_mass[0](2, 2),
      db.added_mass[k](2, 2), c.damping[0](0, 0), db.damping[k](0, 0), c.damping[0](2, 2),
      db.damping[k](2, 2), std::abs(c.excitation[0][0](0)), std::abs(db.excitation[0][k](0)),
      std::abs(c.excitation[0][0](2)), std::abs(db.excitation[0][k](2)),
      std::abs(c.excitation[0][0](4)), std::abs(db.excitation[0][k](4)));
  EXPECT_LT(rel(c.added_mass[0](0, 0), db.added_mass[k](0, 0)), 0.05);
  EXPECT_LT(rel(c.added_mass[0](2, 2), db.added_mass[k](2, 2)), 0.05);
  EXPECT_LT(rel(c.damping[0](0, 0), db.damping[k](0, 0)), 0.05);
  EXPECT_LT(rel(c.damping[0](2, 2), db.damping[k](2, 2)), 0.05);
  EXPECT_LT(rel(std::abs(c.excitation[0][0](0)), std::abs(db.excitation[0][k](0))), 0.05);
  EXPECT_LT(rel(std::abs(c.excitation[0][0](2)), std::abs(db.excitation[0][k](2))), 0.05);
  EXPECT_LT((c.stiffness - db.stiffness).norm(), 1e-6 * db.stiffness.norm());
}

}  // namespace
}  // namespace bs::studies
