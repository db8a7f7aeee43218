// The "froude-krylov" model coupled to the 7-DOF dynamics on the shipped Case III scenario:
// free-decay frequencies inside the experimental bands (docs/physics.md "Reference facts and
// assumptions": pitch 0.79-0.81 Hz with the calibrated gyration radius; heave: the linear
// prediction from the exact C33 and A33(inf) and the experiment's 0.99 +- 0.02 Hz - see the note in
// the test), the hull settling with the waterline at the equator, and the regular-wave pitch
// response peaking near the pitch natural frequency.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "hydro/decay.hpp"
#include "hydro/fk_model.hpp"
#include "physics/analysis.hpp"
#include "physics/simulation.hpp"

using namespace bs;
using namespace bs::hydro;

namespace {
const std::string kCase3 =
    std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/case3-no-pendulum.toml";
}

TEST(FkModel, CaseThreeDecayFrequenciesInBands) {
  Scenario p = Scenario::load_file(kCase3);
  ASSERT_EQ(p.text("hydro.model"), "froude-krylov");
  DecayRun heave = run_decay(p, kCase3, DecayMode::Heave, 0.03, 8.0);
  DecayRun pitch = run_decay(p, kCase3, DecayMode::Pitch, 0.1, 8.0);
  DecayRun roll = run_decay(p, kCase3, DecayMode::Roll, 0.1, 8.0);
  std::printf(
      "Case III decay: heave %.4f Hz (zeta %.4f), pitch %.4f Hz (zeta %.5f), roll %.4f Hz\n",
      heave.result.damped_frequency_hz, heave.result.damping_ratio,
      pitch.result.damped_frequency_hz, pitch.result.damping_ratio,
      roll.result.damped_frequency_hz);
  // Heave is not calibrated (mass = displacement): it follows from C33 = rho g pi a^2
  // and A33(inf) = rho pi a^3 / 3, both now within 0.2 % of exact, and the damping. That gives
  // 0.993 Hz, 0.003 Hz above the 0.95-0.99 band (the earlier 0.989 Hz came from a 2.35 %
  // too-large added mass) and inside the experiment's 0.99 +- 0.02 Hz (docs/validation.md).
  const double a = 0.25, rho = 1000, g = 9.81, m = 32.7249;
  const double wn = std::sqrt(rho * g * kPi * a * a / (m + rho * kPi * a * a * a / 3));
  const double zeta = heave.result.damping_ratio;
  const double f_lin = wn * std::sqrt(1 - zeta * zeta) / (2 * kPi);
  std::printf("heave: linear prediction %.4f Hz (zeta %.4f), measured %.4f Hz (%+.2f %%)\n", f_lin,
              zeta, heave.result.damped_frequency_hz,
              100 * (heave.result.damped_frequency_hz / f_lin - 1));
  EXPECT_NEAR(heave.result.damped_frequency_hz, f_lin, 0.005 * f_lin);
  EXPECT_NEAR(heave.result.damped_frequency_hz, 0.99, 0.02);
  EXPECT_GE(pitch.result.damped_frequency_hz, 0.79);
  EXPECT_LE(pitch.result.damped_frequency_hz, 0.81);
  EXPECT_NEAR(roll.result.damped_frequency_hz, pitch.result.damped_frequency_hz, 1e-3);
  EXPECT_GT(heave.result.damping_ratio, 0.03);  // Hulme damping + drag
  EXPECT_GE(pitch.result.zero_crossings, 10);
}

TEST(FkModel, CaseThreeSettlesWithWaterlineAtEquator) {
  Scenario p = Scenario::load_file(kCase3);
  p.set("waves.type", std::string("none"));
  p.set("initial.position", std::vector<double>{0, 0, 0.02});
  p.set("solver.dt", 0.0125);
  auto model = std::make_shared<const Model>(Model::build(p, kCase3));
  Simulation sim(model);
  sim.advance_to(25.0, 0, nullptr);
  const double z = sim.sample_now().position.z();
  std::printf("Case III after 25 s of heave decay from +2 cm: z = %.3e m\n", z);
  EXPECT_LT(std::abs(z), 1e-3);
}

TEST(FkModel, PitchResponsePeaksNearNaturalFrequency) {
  Scenario p = Scenario::load_file(kCase3);
  const double fn = run_decay(p, kCase3, DecayMode::Pitch, 0.1, 8.0).result.damped_frequency_hz;
  double best = 0, f_best = 0, fe_best = 0, rao_lo = 0, rao_hi = 0;
  for (double f : {0.65, 0.72, 0.78, 0.82, 0.88, 1.0}) {
    Scenario q = p;
    q.set("waves.frequency_hz", f);
    q.set("waves.amplitude", 0.031);
    q.set("solver.duration", 30.0);
    auto model = std::make_shared<const Model>(Model::build(q, kCase3));
    Simulation sim(model);
    RunAnalysis a(*model, model->duration);
    auto on = [&](const Sample& s) { a.add(s); };
    sim.advance_to(a.window().t0, model->output_rate, on, true);
    const Sample s0 = sim.sample_at(a.window().t0);
    sim.advance_to(model->duration, model->output_rate, on);
    a.set_window_ends(s0, sim.sample_at(model->duration));
    const double rao = a.pitch_amplitude() / (model->waves.k() * model->waves.amplitude());
    std::printf("f %.2f Hz: pitch RAO %.3f, drift %.4f m/s, encounter %.3f Hz\n", f, rao,
                a.drift_speed(), a.encounter_frequency_hz());
    if (f == 0.65) rao_lo = rao;
    if (f == 1.0) rao_hi = rao;
    if (rao > best) {
      best = rao;
      f_best = f;
      fe_best = a.encounter_frequency_hz();
    }
  }
  std::printf("peak at %.2f Hz (encounter %.3f Hz), pitch natural frequency %.3f Hz\n", f_best,
              fe_best, fn);
  EXPECT_NEAR(fe_best, fn, 0.05);
  EXPECT_GT(best, 1.5 * rao_lo);
  EXPECT_GT(best, 1.5 * rao_hi);
}

TEST(FkModel, StateRestoreReproducesRunAndAddedMassUpdates) {
  Scenario p = Scenario::load_file(kCase3);
  p.set("hydro.added_mass_interval", std::int64_t(7));
  auto model = std::make_shared<const Model>(Model::build(p, kCase3));
  Simulation a(model);
  a.advance_to(4.0, 0, nullptr);
  const State saved = a.state();
  a.advance_to(6.0, 0, nullptr);
  Simulation b(model);
  b.set_state(saved);
  b.advance_to(6.0, 0, nullptr);
  EXPECT_TRUE((a.state().y.array() == b.state().y.array()).all());
  auto* fk = dynamic_cast<FroudeKrylovModel*>(&a.hydro());
  ASSERT_NE(fk, nullptr);
  EXPECT_EQ(fk->added_mass_updates(), static_cast<int>(a.state().step / 7));
}

TEST(FkModel, SnapshotCarriesWettedPanelsAndPressures) {
  Scenario p = Scenario::load_file(kCase3);
  p.set("waves.type", std::string("none"));
  auto model = std::make_shared<const Model>(Model::build(p, kCase3));
  Simulation sim(model);
  sim.step();
  FrameSnapshot s = sim.snapshot_at(sim.time());
  ASSERT_FALSE(s.wetted.empty());
  double area = 0;
  for (const auto& w : s.wetted) {
    geom::PanelGeom g = geom::polygon_geometry(w.polygon);
    area += g.area;
    EXPECT_NEAR(w.pressure, -1000 * 9.81 * g.centroid.z(), 1e-6);
  }
  EXPECT_NEAR(area, 2 * kPi * 0.0625, 0.01 * 2 * kPi * 0.0625);  // wet hemisphere 2 pi a^2
}
