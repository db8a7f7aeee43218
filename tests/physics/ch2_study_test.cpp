// Tests of the Chapter 2 prescribed-motion model (engine/physics/hydro_basic, ch2_study):
// prescribed kinematics are consistent (velocities = derivatives of positions), eq. 2.5 (zero
// pitch lag cancels the surge and gravity excitation: far less power than with a 90 degree lag),
// and the power-map CSV for the Ch. 2 parameters (1 kg, 0.25 m) is produced; the map and the
// bifurcation runs report their progress.
#include "physics/ch2_study.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <utility>
#include <vector>

#include "physics/basic_models.hpp"
#include "test_util.hpp"

using namespace bs;
using namespace bs::test;

TEST(Prescribed, VelocitiesAreDerivativesOfPositions) {
  Scenario p = scenario("prescribed-ch2.toml");
  p.set("waves.ramp_periods", 2.0);
  p.set("waves.direction_deg", 30.0);
  auto m = model_of(p);
  PrescribedModel pm(*m);
  const double h = 1e-6;
  for (double t : {0.3, 1.1, 2.9, 5.0}) {
    auto a = pm.prescribed(t - h), b = pm.prescribed(t + h), c = pm.prescribed(t);
    const Vec3 Xd = (b.position - a.position) / (2 * h);
    EXPECT_LT((c.orientation.toRotationMatrix() * c.v - Xd).norm(), 1e-7);
    // Body angular velocity from the quaternion rate: w = 2 q* qdot.
    Quat qd;
    qd.coeffs() = (b.orientation.coeffs() - a.orientation.coeffs()) / (2 * h);
    const Quat wq = c.orientation.conjugate() * qd;
    EXPECT_LT((2 * wq.vec() - c.w).norm(), 1e-7);
    EXPECT_LT(((b.v - a.v) / (2 * h) - c.v_dot).norm(), 1e-6);
    EXPECT_LT(((b.w - a.w) / (2 * h) - c.w_dot).norm(), 1e-6);
  }
  // Heave follows the wave with RAO 1 after the ramp; pitch amplitude is k a.
  auto s = pm.prescribed(10.0);
  EXPECT_NEAR(s.position.z(), m->waves.elevation(0, 0, 10.0), 1e-12);
}

TEST(Prescribed, ZeroPitchLagGivesFarLessPowerThanNinety) {
  // Eq. 2.5: in phase, gravity and surge cancel along body x to first order in ka; what is
  // left is O(ka) smaller (heave at 2w, centripetal). Steepness ka = 0.05 at every frequency.
  Scenario p = scenario("prescribed-ch2.toml");
  Ch2Options opt;  // 10 periods at T/1000
  for (double f : {0.7, 0.9, 1.1}) {
    const double k = std::pow(2 * kPi * f, 2) / 9.81;
    p.set("waves.amplitude", 0.05 / k);
    const double p0 = ch2_mean_power(p, 0.0, f, opt);
    const double p90 = ch2_mean_power(p, 90.0, f, opt);
    std::printf("f = %.2f Hz, ka = 0.05: mean power lag 0: %.3e W, lag 90: %.3e W\n", f, p0, p90);
    EXPECT_LT(p0, 0.05 * p90) << f;
  }
}

TEST(Prescribed, PowerMapMatchesTheSampledDamperPower) {
  Scenario p = scenario("prescribed-ch2.toml");
  ASSERT_DOUBLE_EQ(p.real("pendulum.mass"), 1.0);
  ASSERT_DOUBLE_EQ(p.real("pendulum.arm_length"), 0.25);
  std::vector<double> lags, freqs;
  for (int i = 0; i <= 6; ++i) lags.push_back(30.0 * i);
  for (int i = 0; i <= 6; ++i) freqs.push_back(0.6 + 0.1 * i);
  Ch2Options opt;  // 10 periods at T/1000, as in Ch. 2
  auto map = ch2_power_map(p, lags, freqs, opt);
  ASSERT_EQ(map.size(), 49u);
  double best = 0, at_zero = 0, best_lag = 0, best_f = 0;
  for (const auto& pt : map) {
    EXPECT_GE(pt.mean_power, 0.0);
    if (pt.mean_power > best) {
      best = pt.mean_power;
      best_lag = pt.lag_deg;
      best_f = pt.frequency_hz;
    }
    if (pt.lag_deg == 0.0) at_zero = std::max(at_zero, pt.mean_power);
  }
  EXPECT_LT(at_zero, 0.2 * best);
  // The best point, simulated on its own and sampled: the map's mean power is the damper's
  // c <eta7_dot^2> (trapezoidal quadrature of the sampled rate, not the energy integral that the
  // map divides by the time).
  Scenario q = p;
  q.set("hydro.pitch_phase_lag_deg", best_lag);
  q.set("waves.frequency_hz", best_f);
  q.set("solver.steps_per_period", std::int64_t{1000});
  const double T = 1.0 / best_f, duration = opt.periods * T;
  q.set("solver.duration", duration);
  Simulation sim(model_of(q));
  const double rate = 200.0 * best_f;  // 200 samples per period
  double power = 0;
  long n = 0;
  sim.advance_to(
      duration, rate,
      [&](const Sample& s) {
        const double w = (s.t == 0 || std::abs(s.t - duration) < 1e-9) ? 0.5 : 1.0;
        power += w * q.real("pto.damping") * s.eta7_dot * s.eta7_dot / rate;
        ++n;
      },
      true);
  EXPECT_EQ(n, 200 * opt.periods + 1);
  EXPECT_NEAR(power / duration, best, 0.01 * best)
      << "best point " << best_lag << " deg, " << best_f << " Hz";
}

TEST(Prescribed, BifurcationSamplesOncePerPeriod) {
  Scenario p = scenario("prescribed-ch2.toml");
  Ch2Options opt;
  opt.steps_per_period = 200;
  opt.bif_periods = 30;
  opt.bif_transient = 20;
  auto pts = ch2_bifurcation(p, {0.8, 1.0}, {1.0}, opt);
  ASSERT_EQ(pts.size(), 20u);
  EXPECT_EQ(pts.front().period_index, 21);
  EXPECT_EQ(pts[9].period_index, 30);
}

// Short map and bifurcation runs (3 and 6 periods at 100 steps) on two worker threads.
Ch2Options short_runs_on_two_workers() {
  Ch2Options opt;
  opt.periods = 3;
  opt.steps_per_period = 100;
  opt.bif_periods = 6;
  opt.bif_transient = 3;
  opt.threads = 2;
  return opt;
}

// The progress of the map and the bifurcation runs (the `ch2-map` command's bar), from two
// worker threads: one call per finished run, done counting up to the total, one call at a time;
// the results are those without it.
TEST(Prescribed, PowerMapAndBifurcationReportProgress) {
  Scenario p = scenario("prescribed-ch2.toml");
  Ch2Options opt = short_runs_on_two_workers();
  const auto plain = ch2_power_map(p, {0, 90}, {0.8, 0.9, 1.0}, opt);
  std::vector<std::pair<double, double>> calls;
  std::atomic<int> inside{0}, overlapped{0};
  opt.progress = [&](double done, double total) {
    if (++inside > 1) ++overlapped;
    calls.emplace_back(done, total);
    --inside;
  };
  const auto map = ch2_power_map(p, {0, 90}, {0.8, 0.9, 1.0}, opt);
  ASSERT_EQ(calls.size(), 6u);
  for (size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].first, static_cast<double>(i + 1));
    EXPECT_EQ(calls[i].second, 6.0);
  }
  for (size_t i = 0; i < map.size(); ++i) EXPECT_EQ(map[i].mean_power, plain[i].mean_power);
  calls.clear();
  const auto bif = ch2_bifurcation(p, {0.8, 1.0}, {0.5, 1.5}, opt);
  ASSERT_EQ(calls.size(), 4u);
  EXPECT_EQ(calls.back(), std::make_pair(4.0, 4.0));
  EXPECT_EQ(overlapped, 0);
  EXPECT_EQ(bif.size(), 12u);
}

// A progress callback that throws (the `ch2-map` command's on an interrupt) from a worker thread:
// no run starts after it, the exception reaches the caller (no std::terminate), and the results
// keep every run that finished - the values of an uninterrupted map, the others NaN and not done.
TEST(Prescribed, ThrowingProgressKeepsTheFinishedRuns) {
  struct Stop {};
  Scenario p = scenario("prescribed-ch2.toml");
  Ch2Options opt = short_runs_on_two_workers();
  const std::vector<double> lags = {0, 30, 60, 90}, freqs = {0.8, 0.9, 1.0};
  const auto plain = ch2_power_map(p, lags, freqs, opt);
  const auto plain_bif = ch2_bifurcation(p, {0.8, 1.0}, {0.5, 1.5}, opt);
  int calls = 0;
  opt.progress = [&](double, double) {
    if (++calls >= 3) throw Stop{};
  };
  std::vector<Ch2PowerPoint> map;
  EXPECT_THROW(ch2_power_map(map, p, lags, freqs, opt), Stop);
  ASSERT_EQ(map.size(), plain.size());
  int done = 0;
  for (size_t i = 0; i < map.size(); ++i) {
    EXPECT_EQ(map[i].lag_deg, plain[i].lag_deg);
    EXPECT_EQ(map[i].frequency_hz, plain[i].frequency_hz);
    if (map[i].done) {
      ++done;
      EXPECT_EQ(map[i].mean_power, plain[i].mean_power) << i;
    } else {
      EXPECT_TRUE(std::isnan(map[i].mean_power)) << i;
    }
  }
  EXPECT_EQ(done, calls);  // each finished run reported once, the one that threw included
  EXPECT_GE(done, 3);
  EXPECT_LE(done, 4);  // the other worker's run under way, no more
  calls = 0;
  std::vector<Ch2BifRun> runs;
  EXPECT_THROW(ch2_bifurcation(runs, p, {0.8, 1.0}, {0.5, 1.5}, opt), Stop);
  ASSERT_EQ(runs.size(), 4u);
  std::vector<Ch2BifPoint> expected;
  size_t k = 0;
  for (const auto& r : runs) {
    if (r.done) expected.insert(expected.end(), plain_bif.begin() + k, plain_bif.begin() + k + 3);
    k += 3;
  }
  const auto kept = ch2_bifurcation_samples(runs);
  ASSERT_EQ(kept.size(), expected.size());
  ASSERT_GE(kept.size(), 9u);
  for (size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(kept[i].frequency_hz, expected[i].frequency_hz);
    EXPECT_EQ(kept[i].initial_angle, expected[i].initial_angle);
    EXPECT_EQ(kept[i].period_index, expected[i].period_index);
    EXPECT_EQ(kept[i].eta7_dot, expected[i].eta7_dot);
  }
}
