// Explorer session apply rules. References: (1) a reset-type change reproduces a fresh run with
// the value set up front, sample for sample; (2) a live clutch-torque change keeps the state
// continuous and the energy balance E_mech + E_pto - W_ext = E_mech(0) (an independent
// conservation law of the vacuum model) to integration accuracy; the clutch torque afterwards
// never exceeds the new value and reaches it while slipping.
#include "session/session.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"

using namespace bs;
using namespace bs::ui;

namespace {

Scenario scenario(const std::string& name) {
  return Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/" + name);
}

double energy_balance(Session& s) {
  const Sample x = s.sample_now();
  return s.sim().mechanical_energy(s.sim().state().y) + x.energy_absorbed - x.work_external;
}

}  // namespace

TEST(Session, ApplyRules) {
  EXPECT_EQ(apply_mode("pto.torque"), Apply::Live);
  EXPECT_EQ(apply_mode("waves.frequency_hz"), Apply::Reset);
  EXPECT_EQ(apply_mode("pendulum.initial_angle"), Apply::Reset);
  EXPECT_EQ(apply_mode("render.camera.azimuth_deg"), Apply::View);
}

TEST(Session, ResetChangeEqualsFreshRun) {
  Scenario p = scenario("default.toml");
  Session a(p);
  a.advance_to(2.0);
  EXPECT_EQ(a.set("waves.frequency_hz", 0.75), Apply::Reset);
  EXPECT_EQ(a.time(), 0.0);
  a.advance_to(4.0);
  p.set("waves.frequency_hz", 0.75);
  Session b(p);
  b.advance_to(4.0);
  ASSERT_EQ(a.samples().size(), b.samples().size());
  for (size_t i = 0; i < a.samples().size(); ++i) {
    EXPECT_EQ(a.samples()[i].t, b.samples()[i].t);
    EXPECT_EQ(a.samples()[i].eta7, b.samples()[i].eta7);
    EXPECT_EQ(a.samples()[i].euler.y(), b.samples()[i].euler.y());
  }
}

TEST(Session, InvalidChangeLeavesEverythingUnchanged) {
  Session s(scenario("default.toml"));
  s.advance_to(1.0);
  const double t = s.time();
  EXPECT_THROW(s.set("pto.torque", -1.0), InputError);
  EXPECT_THROW(s.set("no.such", 1.0), InputError);
  EXPECT_EQ(s.time(), t);
  EXPECT_EQ(s.params().real("pto.torque"), 0.17);
}

TEST(Session, LiveTorqueChangeConservesEnergyAndLimitsTorque) {
  Scenario p = scenario("vacuum-pitch-moment.toml");
  p.set("pto.type", std::string("hysteresis"));
  p.set("pto.torque", 0.3);
  // A yaw moment turns the hull about the pendulum axis: the clutch holds (0.3 N m) or slips.
  p.set("external.moment", std::vector<double>{0.0, 0.0, 1.0});
  p.set("solver.duration", 8.0);
  Session s(p);
  const double e0 = energy_balance(s);
  s.advance_to(3.0);
  const double before = energy_balance(s);
  const Sample x0 = s.sample_now();
  const size_t n_before = s.samples().size();
  EXPECT_EQ(s.set("pto.torque", 0.05), Apply::Live);
  EXPECT_EQ(s.time(), x0.t);  // continues, no reset
  const Sample x1 = s.sample_now();
  EXPECT_EQ(x1.position, x0.position);
  EXPECT_EQ(x1.eta7, x0.eta7);
  EXPECT_EQ(x1.eta7_dot, x0.eta7_dot);
  EXPECT_EQ(x1.energy_absorbed, x0.energy_absorbed);
  s.advance_to(8.0);
  const double after = energy_balance(s);
  const double scale = std::abs(e0) + 1.0;
  std::printf("energy balance error: %.3g J before, %.3g J after the change (E0 = %.6g J)\n",
              before - e0, after - e0, e0);
  EXPECT_LT(std::abs(before - e0), 1e-6 * scale);
  EXPECT_LT(std::abs(after - e0), 1e-6 * scale);
  // Samples are continuous in time across the change (no gap, no duplicate).
  const auto& v = s.samples();
  for (size_t i = 1; i < v.size(); ++i) EXPECT_NEAR(v[i].t - v[i - 1].t, 1.0 / 50, 1e-9);
  double max_torque = 0;
  for (size_t i = n_before; i < v.size(); ++i) {
    EXPECT_LE(std::abs(v[i].pto_torque), 0.05 + 1e-9) << v[i].t;
    max_torque = std::max(max_torque, std::abs(v[i].pto_torque));
  }
  EXPECT_NEAR(max_torque, 0.05, 1e-9);  // the weaker clutch slips
  EXPECT_GT(s.samples().back().energy_absorbed, x0.energy_absorbed);
}

TEST(Session, LiveChangeAtStartIsAFreshRun) {
  Scenario p = scenario("default.toml");
  Session a(p);
  a.set("pto.torque", 0.12);
  a.advance_to(3.0);
  p.set("pto.torque", 0.12);
  Session b(p);
  b.advance_to(3.0);
  ASSERT_EQ(a.samples().size(), b.samples().size());
  EXPECT_EQ(a.samples().back().eta7, b.samples().back().eta7);
}

TEST(Session, RunToGivesExactSummaryAndLiveSummaryAgrees) {
  Session s(scenario("default.toml"));
  s.run_to(20.0);
  const std::string j = s.summary_json();
  EXPECT_NE(j.find("\"window_ends\": \"exact\""), std::string::npos) << j;
  // Live summary over the last 5 periods vs energy difference of the exact samples.
  const LiveSummary l = s.live_summary(5);
  ASSERT_EQ(l.periods, 5);
  const double T = 1 / 0.9;
  EXPECT_NEAR(l.t0, 20.0 - 5 * T, 1e-12);
  // Independent of the recorded samples' linear interpolation: the energy at exactly t0 from a
  // second run of the same scenario (Hermite interpolation inside the solver step) ...
  Session b(scenario("default.toml"));
  b.advance_to(l.t0);
  const double e0 = b.sim().sample_at(l.t0).energy_absorbed;
  const double e1 = s.samples().back().energy_absorbed;
  EXPECT_NEAR(l.mean_power, (e1 - e0) / (5 * T), 1e-3 * l.mean_power);
  // ... and the time average of the sampled PTO power (trapezoid over the samples inside the
  // window; the clutch power jumps at stick/slip switches, hence the looser tolerance).
  double area = 0, first_t = -1, prev_t = -1, prev_p = 0;
  for (const Sample& x : s.samples()) {
    if (x.t < l.t0) continue;
    if (prev_t >= 0) area += 0.5 * (x.pto_power + prev_p) * (x.t - prev_t);
    if (first_t < 0) first_t = x.t;
    prev_t = x.t;
    prev_p = x.pto_power;
  }
  ASSERT_GT(prev_t - first_t, 4 * T);
  EXPECT_NEAR(area / (prev_t - first_t), l.mean_power, 0.05 * l.mean_power);
  EXPECT_GT(l.mean_power, 0);
}
