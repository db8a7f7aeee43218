// Free-decay analysis against synthetic damped sinusoids with known frequency and damping.
#include <gtest/gtest.h>

#include <cmath>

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
