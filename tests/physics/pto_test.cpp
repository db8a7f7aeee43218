// Tests of the PTO models in engine/physics/simulation: hysteresis clutch stick/slip (locked
// stays locked below the clutch torque, slips above it, no chattering), and the absorbed energy
// against the work of the clutch torque (independent trapezoid quadrature of T_c |eta7_dot|)
// and against the mechanical energy balance.
#include <gtest/gtest.h>

#include <cstdio>

#include "physics/simulation.hpp"
#include "test_util.hpp"

using namespace bs;
using namespace bs::test;

namespace {

// Vacuum, no gravity, a yaw moment N cos(w t) on the hull; the clutch must transmit
// I_p / (I_h + I_p) of it to keep the pendulum turning with the hull.
Scenario yaw_drive(double N, double clutch) {
  Scenario p = scenario("vacuum-pitch-moment.toml");
  p.set("environment.gravity", 0.0);
  p.set("external.moment", std::vector<double>{0, 0, N});
  p.set("external.frequency_rad_s", 3.0);
  p.set("pto.type", std::string("hysteresis"));
  p.set("pto.torque", clutch);
  p.set("pendulum.initial_angle", 0.4);
  p.set("solver.duration", 12.0);
  return p;
}

struct Trace {
  std::vector<Sample> s;
};

Trace run(const Scenario& p, double rate = 1000.0) {
  Simulation sim(model_of(p));
  Trace tr;
  sim.advance_to(
      sim.model().duration, rate, [&](const Sample& s) { tr.s.push_back(s); }, true);
  return tr;
}

}  // namespace

TEST(Clutch, LockedPendulumStaysLockedBelowThreshold) {
  // Holding torque amplitude ~ N * 0.04 / 0.50 = 0.08 N m < 0.17 N m.
  Trace tr = run(yaw_drive(1.0, 0.17));
  double max_torque = 0;
  for (const auto& s : tr.s) {
    EXPECT_EQ(s.eta7_dot, 0.0) << "t = " << s.t;
    EXPECT_EQ(s.eta7, 0.4);
    max_torque = std::max(max_torque, std::abs(s.pto_torque));
  }
  EXPECT_GT(max_torque, 0.05);  // the clutch really carries load
  EXPECT_LE(max_torque, 0.17);
  EXPECT_EQ(tr.s.back().energy_absorbed, 0.0);
}

TEST(Clutch, SlipsAboveThresholdWithoutChattering) {
  // Holding torque amplitude ~ 0.24 N m > 0.17 N m: slip phases every half period.
  Trace tr = run(yaw_drive(3.0, 0.17));
  int slipping = 0, switches = 0;
  bool prev_slip = false;
  for (const auto& s : tr.s) {
    const bool slip = s.eta7_dot != 0.0;
    if (slip) {
      ++slipping;
      // While slipping, the clutch torque is exactly T_c and opposes the relative rate.
      EXPECT_NEAR(std::abs(s.pto_torque), 0.17, 1e-9) << s.t;
      EXPECT_LT(s.pto_torque * s.eta7_dot, 0.0) << s.t;
    } else {
      EXPECT_LE(std::abs(s.pto_torque), 0.17 + 1e-9) << s.t;
    }
    if (slip != prev_slip) ++switches;
    prev_slip = slip;
  }
  EXPECT_GT(slipping, 100);
  // 12 s at 3 rad/s = 5.7 periods; at most two slip phases per period (4 switches each).
  EXPECT_LE(switches, 4 * 6 + 2) << "chattering";
  EXPECT_GE(switches, 4);
  EXPECT_GT(tr.s.back().energy_absorbed, 0.0);
}

TEST(Clutch, AbsorbedEnergyEqualsClutchWork) {
  Scenario p = yaw_drive(3.0, 0.17);
  Trace tr = run(p, 2000.0);
  // Independent quadrature of the clutch work from the sampled rate.
  double work = 0;
  for (size_t i = 1; i < tr.s.size(); ++i)
    work += 0.5 * (tr.s[i].t - tr.s[i - 1].t) *
            (std::abs(tr.s[i].pto_torque * tr.s[i].eta7_dot) +
             std::abs(tr.s[i - 1].pto_torque * tr.s[i - 1].eta7_dot));
  const double E = tr.s.back().energy_absorbed;
  std::printf("clutch: absorbed %.6e J, quadrature of T_c|eta7_dot| %.6e J\n", E, work);
  EXPECT_NEAR(E, work, 2e-3 * E);

  // Energy balance: Delta(mechanical energy) = W_external - E_absorbed.
  Simulation sim(model_of(p));
  const double E0 = sim.mechanical_energy(sim.state().y);
  sim.advance_to(12.0, 0, nullptr);
  const double E1 = sim.mechanical_energy(sim.state().y);
  const Sample s = sim.sample_now();
  std::printf("clutch: dE_mech %.6e, W_ext - E_pto %.6e\n", E1 - E0,
              s.work_external - s.energy_absorbed);
  EXPECT_NEAR(E1 - E0, s.work_external - s.energy_absorbed, 1e-6 * s.work_external);
}

TEST(Clutch, LinearDamperPowerIsCTimesRateSquared) {
  Scenario p = yaw_drive(3.0, 0.0);
  p.set("pto.type", std::string("linear"));
  p.set("pto.damping", 0.05);
  Trace tr = run(p);
  for (const auto& s : tr.s) {
    EXPECT_NEAR(s.pto_torque, -0.05 * s.eta7_dot, 1e-12);
    EXPECT_NEAR(s.pto_power, 0.05 * s.eta7_dot * s.eta7_dot, 1e-12);
  }
  EXPECT_GT(tr.s.back().energy_absorbed, 0.0);
}

TEST(Clutch, StartsSlippingWithInitialRateAndLocksWhenItStops) {
  // A spinning pendulum with a weak clutch and no drive decelerates, then locks for good.
  Scenario p = yaw_drive(0.0, 0.02);
  p.set("pendulum.initial_rate", 2.0);
  Trace tr = run(p, 200.0);
  EXPECT_GT(tr.s.front().eta7_dot, 0.0);
  EXPECT_EQ(tr.s.back().eta7_dot, 0.0);
  // Once locked it stays locked.
  bool locked = false;
  for (const auto& s : tr.s) {
    if (s.eta7_dot == 0.0) locked = true;
    if (locked) {
      EXPECT_EQ(s.eta7_dot, 0.0) << s.t;
    }
  }
}
