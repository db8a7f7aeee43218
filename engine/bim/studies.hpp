// Radiation and diffraction studies of the floating hemisphere with the weak-scatterer BIM
// (the `radiation` and `diffraction` commands and the validation tests):
//   radiation: forced sinusoidal motion x_j = A r(t) sin(w t) in calm water (r: start ramp over
//     ramp_periods); F_rad = total - hydrostatic (body exact) - A_inf(t) accel, fitted over the
//     last fit_periods periods as F_rad = -A_jj x_j'' - B_jj x_j';  normalized as Hulme:
//     A / (rho 2/3 pi a^3), B / (rho 2/3 pi a^3 w) (translations; pitch uses a^5).
//   diffraction: the hemisphere fixed at its calm-water pose in regular waves of amplitude H;
//     exciting force F_exc = Froude-Krylov + memory (+ impulsive-incident) in heave and surge,
//     amplitude per unit wave amplitude and phase (deg) relative to the crest at the origin:
//     F = |X| H cos(w t - phase).
// docs/physics.md "Weak-scatterer BIM"; docs/validation.md for the checks.
#pragma once

#include <complex>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "bim/weak_scatterer.hpp"
#include "core/params.hpp"

namespace bs::bim {

// The progress callback of the study runs: time steps done of the run's total.
using StudyProgress = std::function<void(double done, double total)>;

struct StudyConfig {
  double radius = 1.0, freeboard = 0.4;
  int radial = 16, vertical = 9;
  double rho = 1000, g = 9.81;
  // Free-surface grid in wavelengths of the forcing frequency.
  int nodes_per_wavelength = 30;
  double inner_radius = 0.6, beach_width = 1.5, beach_stretch = 1.08, beach_damping = 1.0;
  bool polar = true;           // polar grid around the body (else cartesian)
  double near_spacing = 0.25;  // m next to the body (0: uniform inner spacing)
  double hole_radius = -1;     // polar: first ring radius (< 0: radius + first_ring x h0)
  double first_ring = 0.25;    // hydro.bim.first_ring
  double near_stretch = 1.15;
  double ld = 2, alpha = 1, ld_ref = 1;  // as hydro.bim.desing_*
  double waterplane_margin = 0.1, far_field_factor = 4;
  bool reuse = false;  // dense LU every evaluation (measured faster, docs/validation.md)
  bool mixed = false;  // single-precision LU + double refinement (hydro.bim.solver = mixed)
  double tol = 1e-9;
  int max_iterations = 8;
  int steps_per_period = 100;
  // Raise steps_per_period to the free-surface grid's stability limit when needed (long
  // periods on a fine grid, e.g. ka 0.2); false: a too-large step is refused with an InputError.
  bool auto_steps = true;
  int periods = 8, fit_periods = 3, ramp_periods = 2;
  double far_field_radius = 0;          // m; the far-field momentum-flux probe (0 = off)
  bool memory_rate_following = false;   // hydro.bim.memory_rate = "following"
  bool memory_rate_reciprocal = false;  // hydro.bim.memory_rate = "reciprocal"
  bool impulsive_convective = false;    // hydro.bim.impulsive_velocity = "convective"
  // Progress of a run (may be empty): time steps done of the run's total, every 1 % of them
  // and at the end with done == total (run_radiation, run_diffraction, run_beach).
  StudyProgress progress;
};

// The [hydro.bim] parameters (bim_params.cpp).
void declare_bim_params(ParamTable& t);
// Reads the [hydro.bim] parameters and hull panelling from a Scenario (radius etc. are left to
// the caller).
void apply_params(const Scenario& p, StudyConfig& c);
// BIM options for forcing frequency omega (InputError when the far-field probe's circle would
// reach the numerical beach).
BimOptions make_options(const StudyConfig& c, double omega);
// Steps per period T: c.steps_per_period, raised to the grid's stability limit with
// c.auto_steps; a step still above the limit is refused (InputError).
int time_steps(const WeakScatterer& bim, const StudyConfig& c, double T);

struct RadiationResult {
  double ka = 0, omega = 0;
  double added_mass = 0, damping = 0;  // normalized (Hulme)
  double A = 0, B = 0;                 // dimensional
  double added_mass_inf = 0;           // impulsive (infinite-frequency) part, normalized
  int unknowns = 0, body_panels = 0, fs_nodes = 0;
  int steps_per_period = 0;  // as used (see StudyConfig::auto_steps)
  // Mean horizontal (x) force over the fit periods (N): the pressure force the model applies
  // including -A accel (zero by symmetry for surge and pitch in calm water), the quadratic
  // terms it leaves out, and the far-field momentum flux (c.far_field_radius > 0).
  double mean_force = 0, mean_waterline = 0, mean_velocity_squared = 0, mean_far_field = 0;
  // The far-field (Maruo) mean x force of the radiated waves and their power (bim/maruo.hpp;
  // NaN when the inner region leaves no annulus beyond 2 R for the fit).
  double mean_maruo = std::numeric_limits<double>::quiet_NaN(), radiated_power = 0;
  double wall_s = 0;
  BimTimings timings;
  SolveStats solver;
};
// mode: "heave", "surge" or "pitch"; amplitude in m (rad for pitch).
RadiationResult run_radiation(const StudyConfig& c, const std::string& mode, double ka,
                              double amplitude);

struct DiffractionResult {
  double ka = 0, omega = 0;
  int steps_per_period = 0;                   // as used (see StudyConfig::auto_steps)
  double heave_amp = 0, heave_phase_deg = 0;  // |X3| per unit wave amplitude (N/m), phase
  double surge_amp = 0, surge_phase_deg = 0;
  double heave_fk_amp = 0, surge_fk_amp = 0;  // Froude-Krylov part alone
  // Mean surge (drift) force over the fit periods (N, along the waves): the pressure force the
  // model applies (near field), the diagnostics of BimLoads (waterline band, dropped
  // disturbance-squared pressure, far-field momentum flux when c.far_field_radius > 0).
  double mean_force = 0, mean_waterline = 0, mean_velocity_squared = 0, mean_far_field = 0;
  // The far-field (Maruo) mean x force and the powers it is made of: the scattered waves' and
  // their interference with the incident wave's (their sum is 0 for the fixed body, which
  // absorbs nothing). NaN when the inner region leaves no annulus beyond 2 R for the fit.
  double mean_maruo = std::numeric_limits<double>::quiet_NaN(), radiated_power = 0;
  double interference_power = 0;
  int unknowns = 0;
  double wall_s = 0;
};
DiffractionResult run_diffraction(const StudyConfig& c, double ka, double wave_amplitude);

// Free surface alone (no body, calm deep water): the initial hump eta(r, 0) = A exp(-r^2 / s^2),
// phi = 0, on the grid gs, stepped at dt to t_end; eta at the grid nodes nearest to the points
// (r, 0) of `radii`, at every step (the linear Cauchy-Poisson problem; tests/bim and the
// `free-surface` command compare it with the quadrature of the exact solution).
struct HumpSamples {
  std::vector<double> radius;            // per probe: the node's distance from the centre, m
  std::vector<double> t;                 // s, every step from 0
  std::vector<std::vector<double>> eta;  // [probe][step], m
  int steps = 0;                         // of the whole run (t has steps + 1 once it is done)
};
// `progress` (may be empty): steps done of the total, every 1 % and at the end (done == total).
// `out` is filled step by step: when `progress` throws (an interrupt), it holds every step done
// up to the throw (t.size() - 1 of them, the same values as a shorter run) and the exception
// propagates.
void run_hump(HumpSamples& out, const GridSpec& gs, double A, double s, double dt, double t_end,
              const std::vector<double>& radii, const StudyProgress& progress = {});
HumpSamples run_hump(const GridSpec& gs, double A, double s, double dt, double t_end,
                     const std::vector<double>& radii, const StudyProgress& progress = {});

// Numerical beach: the hemisphere of c heaving x3 = amplitude r(t) sin(w t) (r: the start ramp
// over 2 periods) at ka for c.periods periods at T / c.steps_per_period (raised to the stability
// limit with c.auto_steps, as run_radiation); over the last period the complex amplitude on
// e^{-i w t} of the ring mean of eta1 (its axisymmetric part) on every ring of the inner region
// at r >= 2 R. An outgoing-only field is C H0^(1)(k r) there.
struct BeachRings {
  double ka = 0, omega = 0, k = 0, amplitude = 0;
  std::vector<double> radius;                        // m
  std::vector<std::complex<double>> ring_amplitude;  // m
  int steps_per_period = 0, unknowns = 0;
  double wall_s = 0;
};
BeachRings run_beach(const StudyConfig& c, double ka, double amplitude);

}  // namespace bs::bim
