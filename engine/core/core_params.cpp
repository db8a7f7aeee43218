// Declarations of the core parameters: environment, waves, hull, pendulum, PTO, external load,
// initial state, solver, output and tracer markers. Defaults describe the Case I buoy
// (docs/physics.md "Reference facts and assumptions"); units are SI, angles in rad unless the key
// ends in _deg.
#include "core/param_decl.hpp"

namespace bs {

void declare_core_params(ParamTable& t) {
  using namespace decl;
  real(t, "environment.gravity", "m/s^2", 9.81, 0.0, 100.0, "gravitational acceleration");
  real(t, "environment.water_density", "kg/m^3", 1000.0, 1.0, 1e5, "water density");
  depth(t, "environment.depth", 0.01, 1e5, "water depth: \"infinite\" or metres");

  choice(t, "waves.type", "regular",
         {"none", "regular", "group", "jonswap", "pierson-moskowitz", "spectrum-file"},
         "incident wave field: a regular wave, a regular wave group (waves.group_*), an irregular "
         "sea from a spectrum (hs, tp), or the components of waves.file");
  real(t, "waves.frequency_hz", "Hz", 0.9, 0.01, 20.0, "wave frequency (regular waves)");
  real(t, "waves.amplitude", "m", 0.032, 0.0, 10.0,
       "wave amplitude, half the height (regular waves)");
  real(t, "waves.direction_deg", "deg", 0.0, -360.0, 360.0,
       "direction of travel, from +x toward +y (irregular seas: the mean direction)");
  real(t, "waves.ramp_periods", "periods", 3.0, 0.0, 1000.0,
       "length of the smooth start ramp in wave (peak) periods (0 = none)");
  real(t, "waves.group_overshoot", "", 0.15, 0.0, 2.0,
       "group: leading and trailing waves this fraction higher than the steady amplitude (Sec. "
       "5.7: 10-20 %)");
  real(t, "waves.group_leading_periods", "periods", 2.0, 0.0, 1000.0,
       "group: periods held at the leading waves' height after the rise (the ramp)");
  real(t, "waves.group_steady_periods", "periods", 0.0, 0.0, 1e6,
       "group: periods at the steady amplitude (0: to the end of the run, no trailing waves)");
  real(t, "waves.group_trailing_periods", "periods", 2.0, 0.0, 1000.0,
       "group: periods held at the trailing waves' height before the fall (the ramp)");
  real(t, "waves.hs", "m", 0.064, 0.0, 20.0, "significant wave height 4 sqrt(m0) (spectra)");
  real(t, "waves.tp", "s", 1.1, 0.05, 100.0, "peak period (spectra)");
  real(t, "waves.gamma", "", 3.3, 1.0, 20.0, "JONSWAP peak enhancement factor (1 = PM)");
  integer(t, "waves.components", 100, 1, 5000, "number of wave components (spectra)");
  integer(t, "waves.seed", 1, 0, 4294967295LL,
          "random phases (and spreading directions) seed; the same seed gives the same sea");
  choice(t, "waves.discretization", "equal-frequency", {"equal-frequency", "equal-energy"},
         "component frequencies: a common spacing df (the record repeats after 1/df) or equal "
         "energy per component (no repeat)");
  vec(t, "waves.band", "", {0.5, 3.0}, 0.01, 100.0,
      "frequency band of the components, in multiples of the peak frequency 1/tp");
  choice(t, "waves.spreading", "none", {"none", "cos2s"},
         "directional spreading: unidirectional or D ~ cos^2s((theta - direction) / 2)");
  real(t, "waves.spreading_s", "", 10.0, 0.5, 1000.0, "spreading exponent s of cos2s");
  text(t, "waves.file", "",
       "wave component CSV (frequency_hz, amplitude_m, phase_deg, direction_deg) when type = "
       "\"spectrum-file\"; relative paths beside the scenario first");

  choice(t, "hull.shape", "hemisphere", {"hemisphere", "mesh"}, "hull geometry");
  real(t, "hull.radius", "m", 0.25, 0.01, 100.0, "hemisphere radius");
  real(t, "hull.freeboard", "m", 0.10, 0.0, 100.0,
       "height of the vertical cylindrical topside above the equator");
  text(t, "hull.file", "", "mesh file (STL/OBJ/PLY/glTF) when shape = \"mesh\"");
  real(t, "hull.mass", "kg", 31.7249, 1e-6, 1e9, "hull mass without the pendulum");
  vec(t, "hull.cg", "m", {0.0, 0.0, -0.05}, -1e3, 1e3, "hull centre of gravity (body frame)");
  vec(t, "hull.gyration_radii", "m", {0.14, 0.14, 0.12}, 0.0, 1e3,
      "radii of gyration kxx, kyy, kzz about the CG (used when inertia is all zero)");
  mat3(t, "hull.inertia", "kg m^2", {0, 0, 0, 0, 0, 0, 0, 0, 0}, -1e9, 1e9,
       "inertia tensor about the CG, body axes (all zero = use gyration_radii)");

  flag(t, "pendulum.enabled", true, "carry the internal pendulum");
  real(t, "pendulum.mass", "kg", 1.0, 0.0, 1e6, "pendulum point mass");
  real(t, "pendulum.arm_length", "m", 0.20, 1e-4, 100.0, "arm length from pivot to mass");
  vec(t, "pendulum.pivot", "m", {0.0, 0.0, -0.10}, -1e3, 1e3, "pivot point (body frame)");
  real(t, "pendulum.plane_angle_deg", "deg", 0.0, -180.0, 180.0,
       "tilt of the pendulum plane about the body x axis");
  real(t, "pendulum.initial_angle", "rad", 1.5, -6.2832, 6.2832,
       "initial pendulum angle eta7 in radians (0 = arm along body +x; one turn either way)");
  real(t, "pendulum.initial_rate", "rad/s", 0.0, -1e4, 1e4,
       "initial pendulum rate relative to the hull");

  choice(t, "pto.type", "hysteresis", {"hysteresis", "linear", "none"},
         "power take-off: Coulomb clutch, linear damper or none");
  real(t, "pto.torque", "N m", 0.17, 0.0, 1e6, "hysteresis clutch torque");
  real(t, "pto.damping", "N m s", 0.0, 0.0, 1e6, "linear damper coefficient");

  vec(t, "external.force", "N", {0, 0, 0}, -1e9, 1e9,
      "body-frame force amplitude F, applied as F cos(w t) at the body origin");
  vec(t, "external.moment", "N m", {0, 0, 0}, -1e9, 1e9,
      "body-frame moment amplitude, applied as M cos(w t)");
  real(t, "external.frequency_rad_s", "rad/s", 0.0, 0.0, 1e4,
       "frequency w of the external load (0 = constant)");
  real(t, "external.mooring_stiffness", "N/m", 0.0, 0.0, 1e9,
       "soft horizontal mooring: stiffness of the spring from the body origin to its initial "
       "position (0 = none)");
  real(t, "external.mooring_damping", "N s/m", 0.0, 0.0, 1e9,
       "soft horizontal mooring: damping of the body origin's horizontal velocity");

  vec_or_word(t, "initial.position", "m", 3, {"auto", "equilibrium"}, -1e6, 1e6,
              "body origin position (inertial) [x, y, z]; \"equilibrium\": x = y = 0 and the "
              "calm-water equilibrium heave at the initial orientation, computed before the run; "
              "\"auto\": equilibrium for a mesh hull, [0, 0, 0] for the hemisphere (whose "
              "default masses float it at z = 0)");
  vec(t, "initial.euler_deg", "deg", {0, 0, 0}, -360, 360, "roll, pitch, yaw (3-2-1)");
  vec(t, "initial.velocity", "m/s", {0, 0, 0}, -1e4, 1e4, "body-frame velocity u, v, w");
  vec(t, "initial.angular_velocity", "rad/s", {0, 0, 0}, -1e4, 1e4,
      "body-frame angular velocity p, q, r");

  real(t, "solver.duration", "s", 60.0, 0.0, 1e6, "simulated time");
  real(t, "solver.dt", "s", 0.0, 0.0, 10.0, "time step (0 = wave period / steps_per_period)");
  integer(t, "solver.steps_per_period", 100, 4, 1000000,
          "steps per wave period when dt = 0 (Sec. 4.6: Tp/100)");
  choice(t, "solver.integrator", "ab4", {"ab4", "rk4"},
         "Adams-Bashforth 4 with RK4 start, or classical RK4");
  choice(t, "solver.event_hydro", "auto", {"auto", "evaluated", "interpolated"},
         "hydrodynamic loads inside a step with a clutch event and in the multistep restart after "
         "it: evaluated (the model at every event probe and RK4 stage), interpolated (linear in "
         "time between the step's own evaluations; two per restart step), auto = interpolated "
         "for models whose evaluation is expensive (weak-scatterer), evaluated otherwise");

  text(t, "output.dir", "captures/run", "output folder (the CLI's --out overrides)");
  real(t, "output.rate_hz", "Hz", 20.0, 0.01, 1e5, "time-series sampling rate");

  integer(t, "markers.count", 0, 0, 10000, "number of floating tracer markers (Sec. 5.3)");
  real(t, "markers.spacing", "m", 0.2, 1e-6, 1e4,
       "spacing of the markers along the wave direction");
  vec(t, "markers.start", "m", {-2.0, 0.0}, -1e6, 1e6, "horizontal position of the first marker");
}

}  // namespace bs
