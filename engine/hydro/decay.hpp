// Free-decay analysis: damped frequency from the zero crossings of x(t) - x_eq (linear
// interpolation, mean half-period), logarithmic decrement from successive same-sign peaks
// (parabolic interpolation), damping ratio zeta = delta / sqrt(4 pi^2 + delta^2) and undamped
// natural frequency f_n = f_d / sqrt(1 - zeta^2). run_decay() releases the hull from an initial
// heave / pitch / roll offset in calm water and analyses the response.
// Checked against: synthetic damped sinusoids (tests/hydro/decay_test.cpp) and Case III.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/types.hpp"

namespace bs::hydro {

struct DecayResult {
  double damped_frequency_hz = 0, natural_frequency_hz = 0, damping_ratio = 0;
  double log_decrement = 0;
  int zero_crossings = 0, peaks = 0;
  double equilibrium = 0, initial_offset = 0;
  std::vector<double> crossing_times, peak_values;
};

// `min_fraction`: crossings/peaks are used while the envelope is above this fraction of the
// first peak (later ones drown in drag nonlinearity and round-off).
DecayResult analyze_decay(const std::vector<double>& t, const std::vector<double>& x,
                          double equilibrium, double min_fraction = 0.02);

enum class DecayMode { Heave, Pitch, Roll };

struct DecayRun {
  DecayResult result;
  std::vector<double> t, x;  // the analysed signal (m or rad)
  std::string mode;
  double equilibrium = 0;  // x at rest
};

// The sampling rate of the analysed signal.
constexpr double kDecayRateHz = 400.0;

// Progress of a decay run: simulated time done of the duration (s).
using DecayProgress = std::function<void(double t, double duration)>;

// Waves off, the hull displaced by `amplitude` (m for heave, rad for pitch/roll) from its
// scenario initial pose (heave: from the calm-water equilibrium), simulated for `duration`.
// `progress` (may be empty) is called every 1 % of the duration and at the end (t == duration).
// `run` is filled sample by sample: when `progress` throws (an interrupt), it holds the samples up
// to the throw (the same as a shorter run's; mode and equilibrium set, result not yet analysed:
// analyze_decay_run) and the exception propagates.
void run_decay(DecayRun& run, const Scenario& scenario, const std::string& source, DecayMode mode,
               double amplitude, double duration, double rate_hz = kDecayRateHz,
               const DecayProgress& progress = {});
DecayRun run_decay(const Scenario& scenario, const std::string& source, DecayMode mode,
                   double amplitude, double duration, double rate_hz = kDecayRateHz,
                   const DecayProgress& progress = {});

// run.result from run.t, run.x about run.equilibrium; a ModelError naming `source` when a sample
// is not finite (the run diverged).
void analyze_decay_run(DecayRun& run, const std::string& source);

}  // namespace bs::hydro
