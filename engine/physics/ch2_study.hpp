// Chapter 2 study with the prescribed-motion model: mean absorbed power over a grid of pitch
// phase lag and wave frequency, and bifurcation data (pendulum rate sampled once per forcing
// period after transients) over frequency.
#pragma once

#include <functional>
#include <vector>

#include "core/params.hpp"

namespace bs {

struct Ch2Options {
  int periods = 10;             // simulated wave periods per grid point (power map)
  int steps_per_period = 1000;  // Ch. 2 used T/1000
  int bif_periods = 120;        // simulated periods per bifurcation frequency
  int bif_transient = 60;       // periods discarded before sampling
  int threads = 2;
  // Progress (may be empty): runs finished of the total, after every run (a map point, a
  // bifurcation frequency and angle), from the worker threads one call at a time; the last call
  // has done == total.
  std::function<void(double done, double total)> progress;
};

struct Ch2PowerPoint {
  double lag_deg, frequency_hz, mean_power;
  bool done = false;  // its run finished (else mean_power is NaN)
};
struct Ch2BifPoint {
  double frequency_hz, initial_angle;
  int period_index;
  double eta7_dot;
};
// A bifurcation run (a frequency and an initial angle) and its samples once it finished.
struct Ch2BifRun {
  double frequency_hz, initial_angle;
  bool done = false;
  std::vector<Ch2BifPoint> samples{};
};

// Mean power = energy absorbed / simulated time, for one (lag, frequency).
double ch2_mean_power(const Scenario& base, double lag_deg, double frequency_hz,
                      const Ch2Options& opt);

// The runs of the map (lag-major) and of the bifurcation diagram (frequency-major) go to `out`
// as they finish. When opt.progress throws (an interrupt), no further run starts, the runs under
// way finish, `out` keeps every finished run (done) and the exception propagates.
void ch2_power_map(std::vector<Ch2PowerPoint>& out, const Scenario& base,
                   const std::vector<double>& lags_deg, const std::vector<double>& freqs_hz,
                   const Ch2Options& opt);
void ch2_bifurcation(std::vector<Ch2BifRun>& out, const Scenario& base,
                     const std::vector<double>& freqs_hz, const std::vector<double>& initial_angles,
                     const Ch2Options& opt);
// The samples of the finished runs, in their order.
std::vector<Ch2BifPoint> ch2_bifurcation_samples(const std::vector<Ch2BifRun>& runs);

std::vector<Ch2PowerPoint> ch2_power_map(const Scenario& base, const std::vector<double>& lags_deg,
                                         const std::vector<double>& freqs_hz,
                                         const Ch2Options& opt);
std::vector<Ch2BifPoint> ch2_bifurcation(const Scenario& base, const std::vector<double>& freqs_hz,
                                         const std::vector<double>& initial_angles,
                                         const Ch2Options& opt);

}  // namespace bs
