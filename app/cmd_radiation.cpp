// `buoyscope radiation`: forced sinusoidal motion of the floating hemisphere in calm water with
// the weak-scatterer BIM; added mass and damping from a Fourier fit after the transient,
// normalized as Hulme (1982). engine/bim/studies.hpp has the exact definitions.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "bim/studies.hpp"
#include "commands.hpp"
#include "core/error.hpp"

namespace bs::app {
namespace {

const char* kHelp =
    "usage: buoyscope radiation --radius R --mode heave|surge|pitch --ka LIST --out F.csv\n"
    "                           [--amplitude A] [--periods N] [--fit-periods N]\n"
    "                           [--steps-per-period N] [SCENARIO.toml] [--set k=v]...\n\n"
    "Forced motion x = A r(t) sin(w t) (r: smooth ramp over 2 periods) of the hemisphere of\n"
    "radius R (centre on the calm waterline, topside 0.4 R) in calm deep water, w^2 = g ka / R.\n"
    "The radiation force (total minus body-exact hydrostatics minus the impulsive added-mass\n"
    "term) is fitted over the last fit-periods periods as -A33 x'' - B33 x' (mode dof).\n"
    "CSV columns: ka,added_mass,damping (A / (rho 2/3 pi R^3), B / (rho 2/3 pi R^3 w); pitch:\n"
    "R^5), then added_mass_inf (impulsive part), omega, A, B (SI), unknowns, wall_s.\n"
    "Discretization from [hull] and [hydro.bim] of SCENARIO (or the defaults) and --set.\n"
    "Defaults: --amplitude 0.02 R (0.02 rad in pitch), 8 periods, fit 3, 100 steps per period.\n";

std::vector<double> list(const std::string& opt, const std::string& s) {
  std::vector<double> out;
  std::istringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end || !(x > 0) || x > 100)
      throw InputError(opt + " " + s + ": expected a comma-separated list of numbers in (0, 100]");
    out.push_back(x);
  }
  if (out.empty()) throw InputError(opt + ": empty list");
  return out;
}

int run(const std::vector<std::string>& argv) {
  Args args("radiation", argv);
  auto sets = args.values("--set");
  auto radius = args.number("--radius", 1e-3, 1e3);
  auto mode = args.value("--mode");
  auto ka_s = args.value("--ka");
  auto out = args.value("--out");
  auto amp = args.number("--amplitude", 1e-9, 1e3);
  const int periods = static_cast<int>(args.integer("--periods", 3, 1000).value_or(8));
  const int fit = static_cast<int>(args.integer("--fit-periods", 1, 1000).value_or(3));
  const int spp = static_cast<int>(args.integer("--steps-per-period", 10, 100000).value_or(100));
  auto scenario = args.optional_positional();
  args.finish();
  if (!radius) throw InputError("radiation: --radius R is required (m, 0.001 to 1000)");
  if (!mode || (*mode != "heave" && *mode != "surge" && *mode != "pitch"))
    throw InputError("radiation: --mode must be heave, surge or pitch");
  if (!ka_s) throw InputError("radiation: --ka LIST is required (e.g. 0.5,1,2)");
  if (!out) throw InputError("radiation: --out F.csv is required");
  if (fit + 2 > periods) throw InputError("radiation: --fit-periods must be <= --periods - 2");
  const std::vector<double> kas = list("--ka", *ka_s);
  ParamSet p = scenario ? load_scenario(*scenario, sets) : ParamSet();
  if (!scenario)
    for (const auto& s : sets) p.apply_override(s);
  bim::StudyConfig c;
  c.radius = *radius;
  c.freeboard = 0.4 * *radius;
  bim::apply_params(p, c);
  c.periods = periods;
  c.fit_periods = fit;
  c.steps_per_period = spp;
  const double a = amp.value_or(*mode == "pitch" ? 0.02 : 0.02 * *radius);
  std::ostringstream csv;
  csv << "ka,added_mass,damping,added_mass_inf,omega,A,B,unknowns,wall_s\n";
  char line[256];
  for (double ka : kas) {
    bim::RadiationResult r = bim::run_radiation(c, *mode, ka, a);
    std::snprintf(line, sizeof line, "%.6g,%.6g,%.6g,%.6g,%.6g,%.8g,%.8g,%d,%.3f\n", r.ka,
                  r.added_mass, r.damping, r.added_mass_inf, r.omega, r.A, r.B, r.unknowns,
                  r.wall_s);
    csv << line;
    std::cerr << "radiation " << *mode << " ka " << ka << ": added_mass " << r.added_mass
              << " damping " << r.damping << " (" << r.unknowns << " unknowns, " << r.wall_s
              << " s)\n";
  }
  write_text_atomic(*out, csv.str());
  std::cerr << "wrote " << *out << "\n";
  return 0;
}

Register reg({"radiation", "BIM forced-motion radiation: added mass and damping vs ka (CSV)", kHelp,
              run});

}  // namespace
}  // namespace bs::app
