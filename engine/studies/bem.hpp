// The frequency-domain database of a scenario's own hull (the `bem` command) from the
// weak-scatterer BIM, by forced runs in the time domain: at each frequency w
//   radiation, one run per mode j: x_j = a r(t) sin(w t) about the calm-water equilibrium pose
//     (r: smooth start ramp), calm water; the radiation force (total - body-exact hydrostatics -
//     the impulsive term A_inf(t) x'') of every mode i fitted over the last periods as
//     -A_ij x_j'' - B_ij x_j' gives column j of A(w) and B(w); A(inf) is the impulsive added
//     mass, averaged over the fit window;
//   diffraction, one run per wave direction beta: the hull held at that pose in regular waves of
//     amplitude H (crest at the body origin at t = 0); the exciting force (Froude-Krylov with the
//     body-exact hydrostatic change + memory + impulsive-incident + coupling) fitted as
//     Re{X H e^{i w t}}; the mean of the applied pressure force with the quadratic terms (near
//     field) and the far-field momentum flux (when hydro.bim.far_field_radius > 0) per H^2;
//   free-body drift, one more run per direction: the hull moving with its RAO xi = Z^-1 X in
//     those waves (the waves' ramp on the motion too; rotations exp([theta]x), their angular
//     velocity through SO(3)'s left Jacobian), the mean of the whole pressure force including
//     -A_inf(t) x'' and the quadratic terms, and the far-field flux, per H^2.
// The hull's hydrostatic stiffness and mass matrix (the pendulum locked at its initial angle)
// come from the model, K(t) from B(w) (hydrodb/database.hpp). docs/physics.md "Hydrodynamic
// database and Cummins model"; checked against Hulme and Haskind (tests/studies).
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "hydrodb/database.hpp"
#include "physics/model.hpp"

namespace bs::studies {

struct BemRequest {
  std::vector<double> omega;                                      // rad/s
  std::vector<double> beta{0.0};                                  // rad
  std::array<bool, 6> modes{true, true, true, true, true, true};  // radiation modes to force
  // A hull of revolution about the body z axis: only surge, heave and pitch are forced; sway and
  // roll follow by the quarter turn about z (A22 = A11, A44 = A55, A24 = A42 = -A15, likewise B),
  // yaw radiates nothing (a pressure force on a body of revolution has no z moment).
  bool axisymmetric = false;
  double amplitude = 0.02;       // translation amplitude / hull radius
  double rotation = 0.02;        // rad
  double wave_amplitude = 0.01;  // diffraction wave amplitude / hull radius
  // One more run per frequency and direction: the hull moving with its free-body RAO in the
  // waves, for the free body's mean drift (near and far field).
  bool free_drift = true;
  int periods = 8, fit_periods = 3, ramp_periods = 2, steps_per_period = 100;
  double irf_dt = 0, irf_t_end = 0;  // 0: pi / (8 w_max) and 20 longest periods
  // Earlier databases of the same hull and settings (--resume, the per-frequency parts of an
  // interrupted or parallel run): the frequencies they hold are not run again, only what they
  // lack (the free-body drift); empty: run everything.
  std::vector<const hydrodb::HydroDatabase*> previous;
};

// One finished forced run, for progress reports.
struct BemProgress {
  int done = 0, total = 0;
  std::string what;  // "w 3.13 rad/s heave" / "w 3.13 rad/s diffraction beta 0 deg"
  double wall_s = 0;
};

// The calm-water rest pose of a model's hull for the database: the origin above (0, 0) at its
// equilibrium heave, upright.
Vec3 rest_position(const Model& m);
// Hydrostatic stiffness, mass matrix, CG, CB and volume of the model's hull at the rest pose.
void fill_body_properties(const Model& m, hydrodb::HydroDatabase& db);

// The whole database; `progress` is called after every forced run (may be null).
hydrodb::HydroDatabase compute_database(const Model& m, const BemRequest& req,
                                        const std::function<void(const BemProgress&)>& progress);

}  // namespace bs::studies
