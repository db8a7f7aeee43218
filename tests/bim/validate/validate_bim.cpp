// Full-resolution validations of the weak-scatterer BIM (ctest label "validate", run by
// scripts/validate; minutes to hours on 2 cores). Default discretization ([hydro.bim] defaults:
// 30 nodes per wavelength, 16 x 9 body panels, Tp/100):
//   - heave added mass within 5 % and damping within 10 % of the peak damping of Hulme (1982)
//     for 0.2 <= ka <= 2;
//   - surge against Hulme's Table 2 (tests/data) at ka 0.5, 1, 1.4 with the same tolerances;
//   - Nemoh 2 values (tests/data/nemoh-unit-hemisphere-heave.csv) for the unit hemisphere at
//     omega = 1 and 2 rad/s within 5 %;
//   - Haskind: B33 from the diffraction force within 5 % of the radiation B33;
//   - Case III free decay: heave and pitch natural frequencies (reported against 0.99 / 0.79 Hz
//     measured, 0.95 / 0.81 Hz in the dissertation; checked within 10 % of the measured);
//   - a 60 s Case I run at 0.9 Hz, 3.2 cm completes finite with a closed energy bookkeeping.
// Each prints its measured numbers (docs/validation.md records them).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>

#include "bim/hulme.hpp"
#include "bim/studies.hpp"
#include "core/params.hpp"
#include "physics/simulation.hpp"

namespace bs::bim {
namespace {

using test::hulme;
using test::hulme_surge;

StudyConfig defaults() {
  StudyConfig c;
  c.radius = 1.0;
  c.freeboard = 0.4;
  apply_params(Scenario(), c);  // the [hull] / [hydro.bim] defaults
  c.radius = 1.0;
  c.near_spacing = 0.25;
  return c;
}

// Forced `mode` motion at each ka (rows of Hulme's table h) against Hulme: added mass within
// 5 %, damping within 10 % of the largest tabulated damping.
void check_against_hulme(const std::string& mode, std::map<double, std::pair<double, double>> h,
                         std::initializer_list<double> kas) {
  ASSERT_FALSE(h.empty()) << "no Hulme table read for " << mode;
  double peak = 0;
  for (auto& [ka, v] : h) peak = std::max(peak, v.second);
  for (double ka : kas) {
    ASSERT_TRUE(h.count(ka)) << "ka " << ka << " is not a row of the " << mode << " table";
    RadiationResult r = run_radiation(defaults(), mode, ka, 0.02);
    const double A = h[ka].first, B = h[ka].second;
    std::printf(
        "%s ka %.2f: A %.4f (Hulme %.4f, %+.1f %%)  B %.4f (Hulme %.4f, %+.1f %% of "
        "peak)  A_inf %.4f  N %d  %.0f s\n",
        mode.c_str(), ka, r.added_mass, A, 100 * (r.added_mass / A - 1), r.damping, B,
        100 * (r.damping - B) / peak, r.added_mass_inf, r.unknowns, r.wall_s);
    std::fflush(stdout);
    EXPECT_NEAR(r.added_mass, A, 0.05 * A) << mode << " ka " << ka;
    EXPECT_NEAR(r.damping, B, 0.10 * peak) << mode << " ka " << ka;
  }
}

TEST(ValidateBim, HeaveAgainstHulme) {
  check_against_hulme("heave", hulme(), {0.2, 0.5, 1.0, 1.4, 2.0});
}

// Surge against Hulme's Table 2 (tests/data; A_inf exact 0.2732), the heave tolerances.
TEST(ValidateBim, SurgeAgainstHulme) {
  check_against_hulme("surge", hulme_surge(), {0.5, 1.0, 1.4});
}

TEST(ValidateBim, NemohUnitHemisphere) {
  // Unit radius: ka = omega^2 / g. The table has the same layout as Hulme's (first column, then
  // added mass and damping).
  const auto ref = test::read_hulme("nemoh-unit-hemisphere-heave.csv");
  ASSERT_EQ(ref.size(), 2u);
  for (const auto& [w, ab] : ref) {
    const double v[3] = {w, ab.first, ab.second};
    const double ka = w * w / 9.81;
    RadiationResult r = run_radiation(defaults(), "heave", ka, 0.02);
    std::printf(
        "Nemoh omega %.0f: A %.1f kg (Nemoh %.1f, %+.1f %%)  B %.2f N s/m (Nemoh %.2f, "
        "%+.1f %%)\n",
        w, r.A, v[1], 100 * (r.A / v[1] - 1), r.B, v[2], 100 * (r.B / v[2] - 1));
    std::fflush(stdout);
    EXPECT_NEAR(r.A, v[1], 0.05 * v[1]);
    EXPECT_NEAR(r.B, v[2], 0.05 * v[2]);
  }
}

TEST(ValidateBim, HaskindRelation) {
  for (double ka : {0.5, 1.0}) {
    StudyConfig c = defaults();
    RadiationResult r = run_radiation(c, "heave", ka, 0.02);
    DiffractionResult d = run_diffraction(c, ka, 0.01);
    const double w = d.omega, g = c.g, rho = c.rho;
    const double Bh = w * w * w * d.heave_amp * d.heave_amp / (2 * rho * g * g * g);
    std::printf("Haskind ka %.2f: B from |X3| %.2f, radiation B %.2f (%+.1f %%)\n", ka, Bh, r.B,
                100 * (Bh / r.B - 1));
    std::fflush(stdout);
    EXPECT_NEAR(Bh, r.B, 0.05 * r.B);
  }
}

double decay_frequency(const std::string& mode) {
  Scenario p = Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) +
                                   "/assets/scenarios/case3-no-pendulum.toml");
  p.set("hydro.model", std::string("weak-scatterer"));
  p.set("waves.amplitude", 0.0);
  p.set("solver.duration", 6.0);
  if (mode == "heave")
    p.set("initial.position", std::vector<double>{0.0, 0.0, -0.01});
  else
    p.set("initial.euler_deg", std::vector<double>{0.0, 5.0, 0.0});
  auto model = std::make_shared<const Model>(Model::build(p, "case3"));
  Simulation sim(model);
  std::vector<double> t, q;
  sim.advance_to(
      6.0, 200.0,
      [&](const Sample& s) {
        t.push_back(s.t);
        q.push_back(mode == "heave" ? s.position.z() : s.euler.y());
      },
      true);
  double mean = 0;
  for (double v : q) mean += v;
  mean /= q.size();
  std::vector<double> up;
  for (size_t i = 1; i < q.size(); ++i)
    if (q[i - 1] < mean && q[i] >= mean)
      up.push_back(t[i - 1] + (t[i] - t[i - 1]) * (mean - q[i - 1]) / (q[i] - q[i - 1]));
  if (up.size() < 2) return 0;
  return (up.size() - 1) / (up.back() - up.front());
}

TEST(ValidateBim, CaseIIIDecayFrequencies) {
  const double fh = decay_frequency("heave"), fp = decay_frequency("pitch");
  std::printf(
      "Case III decay (BIM): heave %.3f Hz (measured 0.99, dissertation 0.95), pitch "
      "%.3f Hz (measured 0.79, dissertation 0.81)\n",
      fh, fp);
  EXPECT_NEAR(fh, 0.99, 0.099);
  EXPECT_NEAR(fp, 0.79, 0.079);
}

TEST(ValidateBim, CaseIReferenceRun) {
  Scenario p =
      Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml");
  p.set("hydro.model", std::string("weak-scatterer"));
  auto model = std::make_shared<const Model>(Model::build(p, "default"));
  Simulation sim(model);
  const double E0 = sim.mechanical_energy(sim.state().y);
  double xmax = 0;
  sim.advance_to(60.0, 10.0,
                 [&](const Sample& s) { xmax = std::max(xmax, std::abs(s.position.x())); });
  const VecX& y = sim.state().y;
  ASSERT_TRUE(y.allFinite());
  const double E1 = sim.mechanical_energy(y);
  const double W = y[StateLayout::W_HYDRO] + y[StateLayout::W_EXT] - y[StateLayout::E_PTO];
  std::printf(
      "Case I 60 s: drift %.3f m, PTO energy %.3f J, hydro work %.3f J, dE %.4f J, "
      "balance error %.2e J\n",
      y[StateLayout::X], y[StateLayout::E_PTO], y[StateLayout::W_HYDRO], E1 - E0, E1 - E0 - W);
  EXPECT_LT(xmax, 50.0);
  EXPECT_NEAR(E1 - E0, W, 1e-3 * (std::abs(W) + y[StateLayout::E_PTO]) + 1e-3);
}

}  // namespace
}  // namespace bs::bim
