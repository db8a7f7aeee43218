// `buoyscope radiation`: forced sinusoidal motion of the floating hemisphere in calm water with
// the weak-scatterer BIM; added mass and damping from a Fourier fit after the transient,
// normalized as Hulme (1982). engine/bim/studies.hpp has the exact definitions.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "bim/studies.hpp"
#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "study_args.hpp"

namespace bs::app {
namespace {

const char* kDescription =
    "Forced motion x = A r(t) sin(w t) (r: smooth ramp over 2 periods) of the hemisphere of\n"
    "radius R (centre on the calm waterline, topside 0.4 R) in calm deep water, w^2 = g ka / R.\n"
    "The radiation force (total minus body-exact hydrostatics minus the impulsive added-mass\n"
    "term) is fitted over the last fit-periods periods as -A33 x'' - B33 x' (mode dof).\n"
    "CSV columns: ka,added_mass,damping (A / (rho 2/3 pi R^3), B / (rho 2/3 pi R^3 w); pitch:\n"
    "R^5), then added_mass_inf (impulsive part), omega, A, B (SI), unknowns, wall_s, and the\n"
    "mean x force over the fit periods (N): the applied pressure force with -A accel, the\n"
    "waterline and disturbance-squared terms, and the far-field momentum flux (needs --set\n"
    "hydro.bim.far_field_radius=N hull radii); for surge and pitch all vanish by symmetry.\n"
    "Then mean_maruo_x (the far field from the linear wave field, Maruo; NaN when the inner\n"
    "region leaves no annulus beyond 2 R) and radiated_power_w (W, from the same fit).\n"
    "Discretization from [hull] and [hydro.bim] of SCENARIO (or the defaults) and --set.\n";

int run(Args& args) {
  auto mode = args.value("--mode");
  auto amp = args.number("--amplitude", 1e-9, 1e3);
  StudyArgs st = parse_study_args("radiation", args);
  if (!mode || (*mode != "heave" && *mode != "surge" && *mode != "pitch"))
    throw InputError("radiation: --mode must be heave, surge or pitch");
  const double a = amp.value_or(*mode == "pitch" ? 0.02 : 0.02 * st.radius);
  const std::string header =
      "ka,added_mass,damping,added_mass_inf,omega,A,B,unknowns,wall_s,mean_force_x,"
      "mean_waterline_x,mean_velocity_squared_x,mean_far_field_x,mean_maruo_x,radiated_power_w\n";
  const std::string m = *mode;
  return run_study_values(
      "radiation", st, header, "writes " + st.out + ", " + count_text(st.kas.size(), "row"),
      [&](double ka, const bim::StudyConfig& c, std::string& rows) {
        const bim::RadiationResult r = bim::run_radiation(c, m, ka, a);
        char line[512];
        std::snprintf(line, sizeof line,
                      "%.6g,%.6g,%.6g,%.6g,%.6g,%.8g,%.8g,%d,%.3f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                      r.ka, r.added_mass, r.damping, r.added_mass_inf, r.omega, r.A, r.B,
                      r.unknowns, r.wall_s, r.mean_force, r.mean_waterline, r.mean_velocity_squared,
                      r.mean_far_field, r.mean_maruo, r.radiated_power);
        rows += line;
        std::ostringstream msg;
        msg << "radiation " << m << " ka " << ka << ": added_mass " << r.added_mass << " damping "
            << r.damping << " (" << r.unknowns << " unknowns, " << r.wall_s << " s)";
        return msg.str();
      });
}

Register reg(with_study_options(Command{
    "radiation",
    "BIM forced-motion radiation: added mass and damping vs ka (CSV)",
    "[SCENARIO.toml]",
    kDescription,
    {{"--mode", "heave|surge|pitch", "degree of freedom forced (required)"},
     {"--amplitude", "A", "motion amplitude, m (rad in pitch); default 0.02 R (0.02 rad)"}},
    run}));

}  // namespace
}  // namespace bs::app
