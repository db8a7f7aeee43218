// Run summary: mean absorbed power over an integer number of wave periods after the start ramp,
// drift speed, motion amplitudes, encounter frequency, Stokes drift, tracer drift, wave power
// and capture-width ratio, and the energy balance of the run (docs/physics.md "Summary
// quantities").
#pragma once

#include <string>
#include <vector>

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
  // empty, is written as the JSON's last key "window_ends" (a recorded run's summary says
  // whether its ends were exact or interpolated between recorded samples).
  void set_window_ends(const Sample& s0, const Sample& s1, std::string how = "");
  // The force budget's parts (Simulation::load_parts()): their window means go into the JSON.
  void set_load_parts(std::vector<LoadPart> parts) { parts_ = std::move(parts); }
  // Window mean of part k's inertial force (N); zero without window ends.
  Vec3 load_mean(size_t k) const;
  // Summary as a JSON object text.
  std::string json() const;

  double mean_power() const;
  double drift_speed() const;  // along the wave direction
  double pitch_amplitude() const;
  double heave_amplitude() const;
  double tracer_drift() const;
  double encounter_frequency_hz() const;

 private:
  template <class Num>
  std::string load_means_json(const Num& num) const;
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
