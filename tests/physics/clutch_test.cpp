// Tests of engine/physics/clutch: the stick/slip policy on its own (modes, events, torques),
// against the rules written in docs/physics.md "Clutch stick/slip".
#include "physics/clutch.hpp"

#include <gtest/gtest.h>

using namespace bs;

namespace {
PtoProps clutch(double torque) {
  PtoProps p;
  p.type = PtoType::Hysteresis;
  p.torque = torque;
  return p;
}
}  // namespace

TEST(ClutchPolicy, InitialModeFromRateAndHoldingTorque) {
  const ClutchPolicy c(clutch(0.17), true);
  int asked = 0;
  auto hold = [&](double h) {
    return [&asked, h] {
      ++asked;
      return h;
    };
  };
  EXPECT_EQ(c.initial(0.3, hold(0)).mode, ClutchMode::Slipping);
  EXPECT_EQ(c.initial(0.3, hold(0)).dir, 1);
  EXPECT_EQ(c.initial(-0.3, hold(0)).dir, -1);
  EXPECT_EQ(asked, 0);  // a moving pendulum slips whatever holds it
  EXPECT_EQ(c.initial(0.0, hold(0.1)).mode, ClutchMode::Locked);
  EXPECT_EQ(c.initial(0.0, hold(-0.17)).mode, ClutchMode::Locked);  // the limit holds
  const ClutchState s = c.initial(0.0, hold(0.2));
  EXPECT_EQ(s.mode, ClutchMode::Slipping);
  EXPECT_EQ(s.dir, -1);  // slips against the torque that would hold it
  EXPECT_EQ(c.initial(0.0, hold(-0.2)).dir, 1);
  EXPECT_EQ(asked, 4);
}

TEST(ClutchPolicy, OtherPtosAreFree) {
  PtoProps lin;
  lin.type = PtoType::Linear;
  lin.damping = 0.5;
  const ClutchPolicy c(lin, true);
  const ClutchState s = c.initial(0.0, [] { return 1.0; });
  EXPECT_EQ(s.mode, ClutchMode::Free);
  EXPECT_FALSE(c.has_events(s));
  EXPECT_DOUBLE_EQ(c.free_torque(s, 2.0), -1.0);
  EXPECT_EQ(ClutchPolicy(clutch(0.17), false).initial(1.0, [] { return 0.0; }).mode,
            ClutchMode::Free);  // no pendulum, no clutch
}

TEST(ClutchPolicy, EventsAndTorquesOfEachMode) {
  const ClutchPolicy c(clutch(0.17), true);
  const ClutchState slip{ClutchMode::Slipping, -1}, lock{ClutchMode::Locked, 0};
  EXPECT_GT(c.event(slip, -0.5, 0), 0);  // slipping on in its direction
  EXPECT_LT(c.event(slip, 0.1, 0), 0);   // the rate reversed
  EXPECT_GT(c.event(lock, 0, 0.1), 0);
  EXPECT_LT(c.event(lock, 0, -0.2), 0);              // the holding torque exceeds the clutch
  EXPECT_DOUBLE_EQ(c.torque(slip, -0.5, 99), 0.17);  // resists the motion
  EXPECT_DOUBLE_EQ(c.torque(lock, 0, 0.12), 0.12);   // the holding torque while locked
  EXPECT_EQ(c.after_stop(0.1).mode, ClutchMode::Locked);
  EXPECT_EQ(c.after_stop(0.3).dir, -1);
  EXPECT_EQ(c.after_breakaway(-0.3).dir, 1);
}
