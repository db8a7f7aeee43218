// The frequency-domain hydrodynamic database of one rigid body (the `bem` command writes it, the
// time-domain models read it): everything dimensional (SI), about the body origin, inertial
// axes at the mean (calm-water equilibrium) pose, modes surge, sway, heave, roll, pitch, yaw.
// Time convention e^{+i w t} (as WAMIT and WEC-Sim's BEMIO): a complex amplitude z stands for
// Re{z e^{i w t}}; the exciting force per unit wave amplitude X(w, beta) is referred to a wave
// crest at the body origin at t = 0 (eta = A cos(w t) there). docs/physics.md "Hydrodynamic
// database and Cummins model" has the definitions and the checks.
#pragma once

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace bs::hydrodb {

using Cplx = std::complex<double>;
using Vec6c = Eigen::Matrix<Cplx, 6, 1>;
using Mat6c = Eigen::Matrix<Cplx, 6, 6>;

inline const char* const kModeNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

struct HydroDatabase {
  std::string body = "body1";
  std::string source;   // what made it ("buoyscope bem ...", or the imported file)
  std::string made_by;  // read back: the file's /buoyscope/source ("" when it has none)
  double rho = 1000, g = 9.81, depth = INFINITY;
  std::vector<double> omega;              // rad/s, ascending, > 0
  std::vector<double> beta;               // wave directions, rad (0: waves travelling along +x)
  std::vector<Mat6> added_mass, damping;  // [omega]: A(w) (kg, kg m, kg m^2), B(w)
  Mat6 added_mass_inf = Mat6::Zero();
  std::vector<std::vector<Vec6c>> excitation;  // [beta][omega], N/m and N m/m
  // Its Froude-Krylov part (incident pressure with the body-exact hydrostatic change) alone;
  // the rest is the scattering part. Empty when not known (an imported file without it).
  std::vector<std::vector<Vec6c>> excitation_fk;
  Mat6 stiffness = Mat6::Zero();  // hydrostatic C about the origin
  Mat6 mass = Mat6::Zero();       // rigid-body mass matrix about the origin
  // Linear external loads of the scenario (its soft mooring), in the free-body RAO.
  Mat6 external_stiffness = Mat6::Zero(), external_damping = Mat6::Zero();
  Vec3 cg = Vec3::Zero(), cb = Vec3::Zero();  // body frame, m
  double volume = 0;                          // displaced, m^3
  // A body of revolution about its z axis (`bem --axisymmetric`): its excitation and drift in a
  // direction the table lacks are those of a table direction turned about z.
  bool axisymmetric = false;
  // Mean drift force per squared wave amplitude (N/m^2, N m/m^2), [beta][omega]; empty when not
  // computed. Fixed body: near field (pressure integral with the quadratic terms) and far field
  // (momentum flux), surge and sway parts in entries 0 and 1 (yaw moment in 5 for the near field).
  std::vector<std::vector<Vec6>> drift_fixed_near, drift_fixed_far;
  // The same for the free body moving with its RAO (what BEMIO's mean_drift holds, as WAMIT's).
  std::vector<std::vector<Vec6>> drift_free_near, drift_free_far;
  // The Froude-Krylov part of each near-field mean (the incident-wave pressure and hydrostatics
  // on the instantaneous wetted surface under the incident wave, what a body-exact
  // Froude-Krylov model integrates itself); near - fk is the part of the disturbance
  // (radiation and scattering). Empty when not known (an imported file).
  std::vector<std::vector<Vec6>> drift_fixed_fk, drift_free_fk;
  // The far field from the linear wave field (Maruo's momentum conservation, WAMIT's and
  // BEMIO's momentum_conservation; bim/maruo.hpp), surge and sway in entries 0 and 1; empty
  // when not known (an imported file without it, a database of an older bem).
  std::vector<std::vector<Vec6>> drift_fixed_maruo, drift_free_maruo;
  // Radiation impulse response K(t) (N s^-1 ... per unit velocity) on t = 0, dt, ...
  std::vector<double> irf_t;
  std::vector<Mat6> irf;

  int nw() const { return static_cast<int>(omega.size()); }
  int nb() const { return static_cast<int>(beta.size()); }
  // Checks sizes and values; throws InputError naming `what` (a file) and the field.
  void validate(const std::string& what) const;
  // Free-body response amplitude operator xi(w, beta) per unit wave amplitude:
  // [-w^2 (M + A(w)) + i w (B(w) + B_ext) + C + C_ext] xi = X(w, beta), B_ext and C_ext the
  // external loads above plus `b_extra`, `c_extra`.
  Vec6c rao(int iw, int ib, const Mat6& b_extra = Mat6::Zero(),
            const Mat6& c_extra = Mat6::Zero()) const;
  // B(w) and A(w) at any frequency: linear interpolation in the table, B -> 0 and A -> A(inf)
  // linearly to the ends outside it (0 and 2 w_max).
  Mat6 damping_at(double w) const;
  Mat6 added_mass_at(double w) const;
  Vec6c excitation_at(double w, int ib) const;
  Vec6c excitation_fk_at(double w, int ib) const;  // its Froude-Krylov part
};

// K(t) = (2 / pi) int_0^inf B(w) cos(w t) dw of the piecewise-linear B(w) through the table
// (B(0) = 0; beyond the last frequency B falls linearly to 0 over one more table step), in closed
// form per segment, on t = 0, dt, ..., t_end.
void impulse_response(HydroDatabase& db, double dt, double t_end);
// The back transform of the stored K: B_K(w) = int_0^t_end K(t) cos(w t) dt (trapezoid on a
// grid refined 8 times by the closed form's own interpolation) at each table frequency, and its
// largest error relative to max |B_jj| of each mode, over the modes with radiation damping.
struct IrfCheck {
  std::vector<Mat6> damping;  // B_K(w_i)
  double max_relative_error = 0;
  int worst_mode = -1;
  double worst_omega = 0;
};
IrfCheck check_impulse_response(const HydroDatabase& db);

// The undamped natural frequency (rad/s) of the free body's mode j: the eigenvalue w^2 of
// C v = w^2 (M + A(w)) v (both symmetrized; the coupled modes, e.g. pitch with surge when the CG
// is off the origin) whose eigenvector is mostly mode j by kinetic energy, solved for w by fixed
// point with A(w) interpolated in the table; 0 when mode j has no stiffness.
double natural_frequency(const HydroDatabase& db, int j);

}  // namespace bs::hydrodb
