// Tests of engine/physics/waves: dispersion relation, derivatives against central differences,
// Laplace's equation, the free-surface conditions of linear theory, ramp, group speed, power,
// and tracer markers drifting at the Stokes drift (eq. 5.1).
#include "physics/waves.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "physics/analysis.hpp"
#include "physics/simulation.hpp"
#include "test_util.hpp"

using namespace bs;
using namespace bs::test;

namespace {
WaveSpec spec(double depth, double ramp = 0.0) {
  WaveSpec s;
  s.frequency_hz = 0.8;
  s.amplitude = 0.05;
  s.direction_rad = 0.4;
  s.ramp_periods = ramp;
  s.depth = depth;
  return s;
}
}  // namespace

TEST(Waves, DispersionRelation) {
  for (double h : {0.5, 3.2, 50.0}) {
    Waves w(spec(h));
    EXPECT_NEAR(w.omega() * w.omega(), 9.81 * w.k() * std::tanh(w.k() * h), 1e-12);
  }
  Waves deep(spec(INFINITY));
  EXPECT_NEAR(deep.k(), deep.omega() * deep.omega() / 9.81, 1e-14);
  EXPECT_NEAR(deep.group_speed(), 0.5 * deep.phase_speed(), 1e-14);
  EXPECT_NEAR(deep.power_per_metre(1000),
              0.5 * 1000 * 9.81 * 0.05 * 0.05 * 9.81 / (2 * deep.omega()), 1e-9);
  // Shallow limit: c_g -> c.
  Waves shallow(spec(0.001));
  EXPECT_NEAR(shallow.group_speed() / shallow.phase_speed(), 1.0, 2e-3);
}

TEST(Waves, DerivativesMatchFiniteDifferences) {
  for (double depth : {double(INFINITY), 2.0}) {
    Waves w(spec(depth, 2.0));
    const double h = 1e-5;
    for (double t : {0.7, 1.9, 4.0}) {
      const Vec3 p(0.3, -0.2, -0.15);
      const WavePoint a = w.at(p, t);
      EXPECT_NEAR(a.phi_t, (w.at(p, t + h).phi - w.at(p, t - h).phi) / (2 * h), 1e-7);
      EXPECT_NEAR(a.phi_tt, (w.at(p, t + h).phi_t - w.at(p, t - h).phi_t) / (2 * h), 1e-6);
      EXPECT_LT((a.vel_t - (w.at(p, t + h).vel - w.at(p, t - h).vel) / (2 * h)).norm(), 1e-6);
      for (int i = 0; i < 3; ++i) {
        Vec3 e = Vec3::Zero();
        e(i) = h;
        EXPECT_NEAR(a.vel(i), (w.at(p + e, t).phi - w.at(p - e, t).phi) / (2 * h), 1e-8);
        EXPECT_LT((a.hess.col(i) - (w.at(p + e, t).vel - w.at(p - e, t).vel) / (2 * h)).norm(),
                  1e-6);
      }
      EXPECT_NEAR(a.hess.trace(), 0.0, 1e-12);  // Laplace
      // Linear free-surface conditions on z = 0: eta_t = phi_z, g eta = -phi_t (after the
      // ramp; the ramped field is not an exact solution while r(t) changes).
      if (t < w.ramp_time()) continue;
      const WaveSurface s = w.surface(p.x(), p.y(), t);
      const WavePoint z0 = w.at(Vec3(p.x(), p.y(), 0.0), t);
      EXPECT_NEAR(s.eta_t, z0.vel.z(), 1e-12);
      EXPECT_NEAR(9.81 * s.eta, -z0.phi_t, 1e-12);
      EXPECT_NEAR(s.grad.x(),
                  (w.elevation(p.x() + h, p.y(), t) - w.elevation(p.x() - h, p.y(), t)) / (2 * h),
                  1e-8);
    }
  }
}

TEST(Waves, RampIsSmoothAndComplete) {
  Waves w(spec(INFINITY, 3.0));
  EXPECT_EQ(w.ramp(0.0), 0.0);
  EXPECT_EQ(w.ramp(w.ramp_time()), 1.0);
  EXPECT_NEAR(w.ramp(0.5 * w.ramp_time()), 0.5, 1e-15);
  EXPECT_NEAR(w.ramp_dot(1e-9), 0.0, 1e-6);
  EXPECT_NEAR(w.ramp_dot(w.ramp_time() - 1e-9), 0.0, 1e-6);
}

TEST(Waves, TracerMarkersDriftAtStokesDrift) {
  // ka = 0.05 in deep water: Lagrangian mean drift of surface particles = w k a^2 (eq. 5.1).
  Scenario p = scenario("vacuum-pitch-moment.toml");
  p.set("waves.type", std::string("regular"));
  p.set("waves.frequency_hz", 1.0);
  const double k = std::pow(2 * kPi, 2) / 9.81;
  p.set("waves.amplitude", 0.05 / k);
  p.set("waves.ramp_periods", 2.0);
  p.set("external.moment", std::vector<double>{0, 0, 0});
  p.set("markers.count", std::int64_t{3});
  p.set("markers.spacing", 0.37);
  p.set("solver.dt", 0.0);
  p.set("solver.steps_per_period", std::int64_t{100});
  p.set("solver.duration", 40.0);
  auto m = model_of(p);
  Simulation sim(m);
  RunAnalysis an(*m, m->duration);
  sim.advance_to(
      an.window().t0, 10.0, [&](const Sample& s) { an.add(s); }, true);
  const Sample s0 = sim.sample_at(an.window().t0);
  sim.advance_to(m->duration, 10.0, [&](const Sample& s) { an.add(s); });
  an.set_window_ends(s0, sim.sample_at(m->duration));
  const double stokes = m->waves.omega() * m->waves.k() * std::pow(m->waves.amplitude(), 2);
  std::printf("tracer drift %.6e m/s, Stokes drift w k a^2 %.6e m/s (ratio %.4f)\n",
              an.tracer_drift(), stokes, an.tracer_drift() / stokes);
  EXPECT_NEAR(an.tracer_drift(), stokes, 0.02 * stokes);
  EXPECT_NEAR(m->waves.stokes_drift(0.0), stokes, 1e-15);
  EXPECT_NE(an.json().find("tracer_drift_m_s"), std::string::npos);
}

// A wave group (Sec. 5.7's tank runs): leading waves 15 % above the steady amplitude, the steady
// part, trailing waves, then calm; the envelope's derivatives are those of its values.
TEST(Waves, GroupEnvelopeHasLeadingSteadyAndTrailingWaves) {
  WaveSpec s = spec(INFINITY, 2.0);
  s.group.on = true;
  s.group.overshoot = 0.15;
  s.group.leading = 2;
  s.group.steady = 10;
  s.group.trailing = 2;
  const Waves w(s);
  ASSERT_TRUE(w.group());
  const double T = w.period();
  EXPECT_EQ(w.ramp(0.0), 0.0);
  EXPECT_NEAR(w.ramp(2 * T + 1 * T), 1.15, 1e-12);                               // leading waves
  EXPECT_NEAR(w.ramp(2 * T + 2 * T + 1 * T + 5 * T), 1.0, 1e-12);                // steady part
  EXPECT_NEAR(w.ramp(2 * T + 2 * T + T + 10 * T + T + T), 1.15, 1e-12);          // trailing waves
  EXPECT_EQ(w.ramp(2 * T + 2 * T + T + 10 * T + T + 2 * T + 2 * T + 1.0), 0.0);  // calm after
  double worst = 0;
  for (double t = 0.01; t < 22 * T; t += 0.037) {
    const double h = 1e-5;
    const double d1 = (w.ramp(t + h) - w.ramp(t - h)) / (2 * h);
    const double d2 = (w.ramp_dot(t + h) - w.ramp_dot(t - h)) / (2 * h);
    worst = std::max({worst, std::abs(d1 - w.ramp_dot(t)), std::abs(d2 - w.ramp_ddot(t)) * T});
  }
  EXPECT_LT(worst, 1e-6);
  // Without a steady length the steady amplitude lasts to the end.
  s.group.steady = 0;
  EXPECT_NEAR(Waves(s).ramp(1000 * T), 1.0, 1e-15);
}
