// `buoyscope diffraction`: the fixed floating hemisphere in small regular waves with the
// weak-scatterer BIM; heave and surge exciting force per unit wave amplitude and phase.
// engine/bim/studies.hpp has the exact definitions.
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
    "The hemisphere of radius R fixed with its centre on the calm waterline in regular deep-\n"
    "water waves (w^2 = g ka / R, amplitude H ramped over 2 periods). Exciting force =\n"
    "body-exact hydrostatics + Froude-Krylov + diffraction (memory) pressure, fitted over the\n"
    "last fit-periods periods as |X| H cos(w t - phase), phase relative to the crest at the\n"
    "origin. CSV columns: ka,heave_force,heave_phase_deg,surge_force,surge_phase_deg\n"
    "(|X| in N per m of wave amplitude), then heave_fk, surge_fk (Froude-Krylov alone),\n"
    "heave_force_norm = |X3| / (rho g pi R^2), omega, unknowns, wall_s, and the mean surge\n"
    "(drift) force over the fit periods / (rho g H^2 R): drift_near (the pressure force the model\n"
    "applies), drift_waterline and drift_velocity_squared (terms it leaves out), drift_far (the\n"
    "momentum flux through a control circle; needs --set hydro.bim.far_field_radius=N hull "
    "radii), drift_maruo (the far field from the linear wave field, Maruo's momentum\n"
    "conservation: NaN when the inner region leaves no annulus beyond 2 R) with the scattered\n"
    "waves' power and their interference with the incident wave's (W; they cancel for a body\n"
    "that absorbs nothing).\n";

int run(Args& args) {
  auto H = args.number("--wave-amplitude", 1e-9, 1e3);
  StudyArgs st = parse_study_args("diffraction", args);
  const double h = H.value_or(0.01 * st.radius);
  const std::string header =
      "ka,heave_force,heave_phase_deg,surge_force,surge_phase_deg,heave_fk,surge_fk,"
      "heave_force_norm,omega,unknowns,wall_s,drift_near,drift_waterline,"
      "drift_velocity_squared,drift_far,drift_maruo,scattered_power_w,interference_power_w\n";
  return run_study_values(
      "diffraction", st, header, "writes " + st.out + ", " + count_text(st.kas.size(), "row"),
      [&](double ka, const bim::StudyConfig& c, std::string& rows) {
        const bim::DiffractionResult r = bim::run_diffraction(c, ka, h);
        const double norm = c.rho * c.g * kPi * c.radius * c.radius;
        const double dnorm = c.rho * c.g * h * h * c.radius;  // mean drift / (rho g H^2 R)
        char line[512];
        std::snprintf(
            line, sizeof line,
            "%.6g,%.8g,%.4f,%.8g,%.4f,%.8g,%.8g,%.6g,%.6g,%d,%.3f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,"
            "%.6g\n",
            r.ka, r.heave_amp, r.heave_phase_deg, r.surge_amp, r.surge_phase_deg, r.heave_fk_amp,
            r.surge_fk_amp, r.heave_amp / norm, r.omega, r.unknowns, r.wall_s, r.mean_force / dnorm,
            r.mean_waterline / dnorm, r.mean_velocity_squared / dnorm, r.mean_far_field / dnorm,
            r.mean_maruo / dnorm, r.radiated_power, r.interference_power);
        rows += line;
        std::ostringstream msg;
        msg << "diffraction ka " << ka << ": |X3| " << r.heave_amp << " N/m, |X1| " << r.surge_amp
            << " N/m (" << r.unknowns << " unknowns, " << r.wall_s << " s)";
        return msg.str();
      });
}

Register reg(with_study_options(Command{
    "diffraction",
    "BIM fixed-body diffraction: heave/surge exciting force vs ka (CSV)",
    "[SCENARIO.toml]",
    kDescription,
    {{"--wave-amplitude", "H", "incident wave amplitude, m (default 0.01 R)"}},
    run}));

}  // namespace
}  // namespace bs::app
