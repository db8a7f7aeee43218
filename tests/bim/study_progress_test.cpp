// The progress callback of the study runs (StudyConfig::progress, run_hump's argument), which the
// `radiation`, `diffraction`, `beach` and `hump` commands show: called every 1 % of the time
// steps, done increasing, the same total each time and done == total at the end; the results
// are those of a run without it.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "bim/studies.hpp"

namespace bs::bim {
namespace {

using Calls = std::vector<std::pair<double, double>>;

// The tiny discretization of the command-line tests (tests/cli/bim_commands_test.cpp).
StudyConfig tiny(double inner_radius) {
  StudyConfig c;
  c.radius = 0.5;
  c.freeboard = 0.2;
  c.radial = 8;
  c.vertical = 4;
  c.nodes_per_wavelength = 8;
  c.beach_width = 0.5;
  c.inner_radius = inner_radius;
  c.periods = 3;
  c.fit_periods = 1;
  c.steps_per_period = 80;
  return c;
}

void expect_complete(const Calls& calls, const char* what) {
  ASSERT_FALSE(calls.empty()) << what;
  const double total = calls.back().second;
  EXPECT_GT(total, 0) << what;
  EXPECT_EQ(calls.back().first, total) << what;  // the last call: done == total
  EXPECT_LE(calls.size(), 102u) << what;         // every 1 %, not every step
  EXPECT_GE(calls.size(), 50u) << what;
  for (size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].second, total) << what << " call " << i;
    if (i > 0) {
      EXPECT_GT(calls[i].first, calls[i - 1].first) << what << " call " << i;
    }
  }
}

TEST(StudyProgress, RadiationReportsEveryPercentAndEndsAtTheTotal) {
  StudyConfig c = tiny(0.4);
  const RadiationResult plain = run_radiation(c, "heave", 1.0, 0.01);
  Calls calls;
  c.progress = [&](double done, double total) { calls.emplace_back(done, total); };
  const RadiationResult r = run_radiation(c, "heave", 1.0, 0.01);
  expect_complete(calls, "radiation");
  // Every step counted: periods x steps per period (as used), and the step at the end.
  EXPECT_EQ(calls.back().second, c.periods * r.steps_per_period + 1);
  EXPECT_EQ(r.A, plain.A);  // the callback changes nothing
  EXPECT_EQ(r.B, plain.B);
}

TEST(StudyProgress, DiffractionBeachAndHumpEndAtTheTotal) {
  StudyConfig c = tiny(0.4);
  Calls calls;
  c.progress = [&](double done, double total) { calls.emplace_back(done, total); };
  run_diffraction(c, 1.0, 0.005);
  expect_complete(calls, "diffraction");

  StudyConfig b = tiny(0.8);
  Calls beach;
  b.progress = [&](double done, double total) { beach.emplace_back(done, total); };
  const BeachRings rings = run_beach(b, 1.0, 0.01);
  expect_complete(beach, "beach");
  EXPECT_EQ(beach.back().second, b.periods * rings.steps_per_period);

  GridSpec gs;
  gs.spacing = 0.15;
  gs.inner_half = 1.5;
  gs.beach_width = 1.0;
  gs.stretch = 1.1;
  gs.damping_peak = 4.0;
  Calls hump;
  const HumpSamples h = run_hump(gs, 0.01, 0.4, 0.002, 0.2, {0.0}, [&](double done, double total) {
    hump.emplace_back(done, total);
  });
  expect_complete(hump, "hump");
  EXPECT_EQ(hump.back().second, 100);  // 0.2 s at 0.002 s
  EXPECT_EQ(h.t.size(), 101u);
}

}  // namespace
}  // namespace bs::bim
