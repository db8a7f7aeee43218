// Free-decay analysis against synthetic damped sinusoids with known frequency and damping; the
// progress of a decay run.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "hydro/decay.hpp"

using namespace bs;
using namespace bs::hydro;

TEST(Decay, RecoversFrequencyAndDampingOfDampedSinusoid) {
  for (auto [fn, zeta] : {std::pair{0.8, 0.002}, std::pair{0.97, 0.08}, std::pair{2.0, 0.2}}) {
    const double wn = 2 * kPi * fn, wd = wn * std::sqrt(1 - zeta * zeta), eq = 0.013;
    std::vector<double> t, x;
    for (int i = 0; i <= 40000; ++i) {
      const double ti = i * 5e-4;
      t.push_back(ti);
      // Released from rest at offset 0.05: x = A e^{-zeta wn t} (cos wd t + c sin wd t).
      const double c = zeta * wn / wd;
      x.push_back(eq +
                  0.05 * std::exp(-zeta * wn * ti) * (std::cos(wd * ti) + c * std::sin(wd * ti)));
    }
    DecayResult r = analyze_decay(t, x, eq);
    EXPECT_GE(r.zero_crossings, 4);
    EXPECT_NEAR(r.damped_frequency_hz, wd / (2 * kPi), 2e-3 * fn) << fn;
    EXPECT_NEAR(r.natural_frequency_hz, fn, 2e-3 * fn) << fn;
    EXPECT_NEAR(r.damping_ratio, zeta, 0.02 * zeta + 2e-4) << fn;
    EXPECT_NEAR(r.initial_offset, 0.05, 1e-12);
  }
}

// The progress of run_decay (the `decay` command's bar): every 1 % of the simulated time, t
// increasing, the last call t == duration; the signal is that of a run without it.
TEST(Decay, RunReportsProgressToTheDuration) {
  const std::string path =
      std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/case3-no-pendulum.toml";
  Scenario p = Scenario::load_file(path);
  p.set("hydro.model", std::string("froude-krylov"));
  p.set("hydro.database", std::string());
  std::vector<std::pair<double, double>> calls;
  const DecayRun with =
      run_decay(p, path, DecayMode::Pitch, 0.1, 2.0, kDecayRateHz,
                [&](double t, double duration) { calls.emplace_back(t, duration); });
  const DecayRun without = run_decay(p, path, DecayMode::Pitch, 0.1, 2.0);
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.back().first, 2.0);
  EXPECT_LE(calls.size(), 102u);
  EXPECT_GE(calls.size(), 50u);
  for (size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].second, 2.0);
    if (i > 0) {
      EXPECT_GT(calls[i].first, calls[i - 1].first) << i;
    }
  }
  EXPECT_EQ(with.x, without.x);
}
