// Run summary: mean absorbed power over an integer number of wave periods after the start ramp,
// drift speed, motion amplitudes, encounter frequency, Stokes drift, tracer drift, wave power
// and capture-width ratio, and the energy balance of the run (docs/physics.md "Summary
// quantities").
#pragma once

#include <string>
#include <vector>

#include "core/json_fwd.hpp"
#include "physics/model.hpp"
#include "physics/simulation.hpp"

namespace bs {

// The analysis window [t0, t1]: the last whole wave periods in the second half of the run and
// after the ramp; the whole run when no full period fits (then `periods` = 0).
// An irregular sea that repeats uses whole repeat periods when one fits. `warning` says when the
// window is too short for its mean to be trusted (docs/physics.md "Summary quantities").
struct AnalysisWindow {
  double t0 = 0, t1 = 0;
  int periods = 0;         // whole wave (peak) periods in the window
  int repeat_periods = 0;  // whole repeat periods of an irregular sea (0: none used)
  std::string warning;     // empty when the window is long enough
  static AnalysisWindow for_model(const Model& m, double duration);
};

// The energy balance between two samples of a run (docs/physics.md "Summary quantities"):
// dE_mech = W_hydro + W_ext - E_pto, W_hydro = pressure work + damping work (<= 0).
struct EnergyBalance {
  double pressure_work = 0;             // hydrostatic, incident, disturbance, impulsive (J)
  double damping_dissipated = 0;        // -(work of the damping matrix and viscous drag) (J)
  double pto_absorbed = 0;              // J
  double external_work = 0;             // J
  double mechanical_energy_change = 0;  // J
  double error = 0;                     // dE_mech - (W_hydro + W_ext - E_pto) (J)
};
EnergyBalance energy_balance(const Sample& a, const Sample& b);

// How a run that stopped early stopped (run/run.hpp): its summary says why and when instead of
// giving the means.
struct RunStop {
  std::string status;  // "partial" (a ModelError) or "interrupted"
  std::string error;   // why
  double t = 0;        // simulated time reached
  long samples = 0;    // time-series samples written
  double last_sample = 0;
};

class RunAnalysis {
 public:
  RunAnalysis(const Model& m, double duration);
  const AnalysisWindow& window() const { return win_; }
  // Why the run's energy balance says its numbers are not to be trusted (a time step too coarse
  // for the motion, a model error), "" when it closes: |error| above 1 % of the largest energy
  // flow (pressure work, damping, PTO, external work, mechanical energy change) and above 1 mJ.
  std::string energy_warning() const;
  // Why the time step is too coarse for means to trust (fewer than 20 steps per wave period),
  // "" otherwise (Model::build refuses fewer than 4).
  std::string step_warning() const;
  // Non-empty when a model that reads a database's zero-speed coefficients (cummins,
  // froude-krylov with hydro.database) drifts so fast in regular waves that it meets them more
  // than 5 % off the wave frequency, where X(w), B(w) and the drift coefficient were read.
  std::string coefficient_warning() const;
  // Feed every output sample (any order of calls within the run).
  void add(const Sample& s);
  // Exact states at the window ends (Simulation::sample_at(t0), sample_at(t1)). `how`, when not
  // empty, is the summary's last key "window_ends" (whether the ends were exact or interpolated
  // between recorded samples).
  void set_window_ends(const Sample& s0, const Sample& s1, std::string how = "");
  // The force budget's parts (Simulation::load_parts()): their window means go into the summary.
  void set_load_parts(std::vector<LoadPart> parts) { parts_ = std::move(parts); }
  // Window mean of part k's inertial force (N); zero without window ends.
  Vec3 load_mean(size_t k) const;
  // The summary (physics/summary_keys.hpp: its keys and how each is obtained), of the complete
  // run or, with `stop`, of a run that stopped early.
  Json summary(const RunStop* stop = nullptr) const;
  // Its text: summary.json.
  std::string json(const RunStop* stop = nullptr) const;

  double mean_power() const;
  double drift_speed() const;  // along the wave direction
  double pitch_amplitude() const;
  double heave_amplitude() const;
  double tracer_drift() const;
  double encounter_frequency_hz() const;
  // Pitch frequency from the mean up-crossings of the pitch in the window (0 with fewer than 2).
  double pitch_frequency_measured_hz() const;
  // Energy absorbed by the PTO at the window end (without ends: the most of any sample fed).
  double energy_absorbed() const;

  // What the summary reads besides.
  const Model& model() const { return *m_; }
  double duration() const { return duration_; }
  const Sample& window_start() const { return s0_; }
  const Sample& window_end() const { return s1_; }
  const std::string& window_ends_how() const { return window_ends_how_; }
  // The earliest and latest samples fed, and the energy balance between them.
  const Sample& first_sample() const { return first_; }
  const Sample& last_sample() const { return last_; }
  EnergyBalance run_energy_balance() const { return energy_balance(first_, last_); }
  // The load parts with a window mean: all of them once the window ends are set, none before.
  const std::vector<LoadPart>& mean_load_parts() const;
  // Rate of change of the momentum between the window ends (N); zero without them.
  Vec3 momentum_rate() const;

 private:
  const Model* m_;
  std::string window_ends_how_;
  AnalysisWindow win_;
  Sample s0_, s1_;
  bool have_ends_ = false;
  Sample first_, last_;  // earliest and latest samples fed (energy balance over the run)
  bool have_samples_ = false;
  std::vector<double> pitch_, heave_, times_;
  std::vector<LoadPart> parts_;
  double energy_end_ = 0;
  double duration_;
};

}  // namespace bs
