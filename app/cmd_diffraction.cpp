// `buoyscope diffraction`: the fixed floating hemisphere in small regular waves with the
// weak-scatterer BIM; heave and surge exciting force per unit wave amplitude and phase.
// engine/bim/studies.hpp has the exact definitions.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "bim/studies.hpp"
#include "commands.hpp"
#include "core/error.hpp"

namespace bs::app {
namespace {

const char* kHelp =
    "usage: buoyscope diffraction --radius R --ka LIST --out F.csv [--wave-amplitude H]\n"
    "                             [--periods N] [--fit-periods N] [--steps-per-period N]\n"
    "                             [SCENARIO.toml] [--set k=v]...\n\n"
    "The hemisphere of radius R fixed with its centre on the calm waterline in regular deep-\n"
    "water waves (w^2 = g ka / R, amplitude H ramped over 2 periods). Exciting force =\n"
    "body-exact hydrostatics + Froude-Krylov + diffraction (memory) pressure, fitted over the\n"
    "last fit-periods periods as |X| H cos(w t - phase), phase relative to the crest at the\n"
    "origin. CSV columns: ka,heave_force,heave_phase_deg,surge_force,surge_phase_deg\n"
    "(|X| in N per m of wave amplitude), then heave_fk, surge_fk (Froude-Krylov alone),\n"
    "heave_force_norm = |X3| / (rho g pi R^2), omega, unknowns, wall_s.\n"
    "Defaults: --wave-amplitude 0.01 R, 8 periods, fit 3, 100 steps per period.\n";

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
  Args args("diffraction", argv);
  auto sets = args.values("--set");
  auto radius = args.number("--radius", 1e-3, 1e3);
  auto ka_s = args.value("--ka");
  auto out = args.value("--out");
  auto H = args.number("--wave-amplitude", 1e-9, 1e3);
  const int periods = static_cast<int>(args.integer("--periods", 3, 1000).value_or(8));
  const int fit = static_cast<int>(args.integer("--fit-periods", 1, 1000).value_or(3));
  const int spp = static_cast<int>(args.integer("--steps-per-period", 10, 100000).value_or(100));
  auto scenario = args.optional_positional();
  args.finish();
  if (!radius) throw InputError("diffraction: --radius R is required (m, 0.001 to 1000)");
  if (!ka_s) throw InputError("diffraction: --ka LIST is required (e.g. 0.5,1,2)");
  if (!out) throw InputError("diffraction: --out F.csv is required");
  if (fit + 2 > periods) throw InputError("diffraction: --fit-periods must be <= --periods - 2");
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
  const double h = H.value_or(0.01 * *radius);
  std::ostringstream csv;
  csv << "ka,heave_force,heave_phase_deg,surge_force,surge_phase_deg,heave_fk,surge_fk,"
         "heave_force_norm,omega,unknowns,wall_s\n";
  char line[320];
  for (double ka : kas) {
    bim::DiffractionResult r = bim::run_diffraction(c, ka, h);
    const double norm = c.rho * c.g * kPi * c.radius * c.radius;
    std::snprintf(line, sizeof line, "%.6g,%.8g,%.4f,%.8g,%.4f,%.8g,%.8g,%.6g,%.6g,%d,%.3f\n", r.ka,
                  r.heave_amp, r.heave_phase_deg, r.surge_amp, r.surge_phase_deg, r.heave_fk_amp,
                  r.surge_fk_amp, r.heave_amp / norm, r.omega, r.unknowns, r.wall_s);
    csv << line;
    std::cerr << "diffraction ka " << ka << ": |X3| " << r.heave_amp << " N/m, |X1| " << r.surge_amp
              << " N/m (" << r.unknowns << " unknowns, " << r.wall_s << " s)\n";
  }
  write_text_atomic(*out, csv.str());
  std::cerr << "wrote " << *out << "\n";
  return 0;
}

Register reg({"diffraction", "BIM fixed-body diffraction: heave/surge exciting force vs ka (CSV)",
              kHelp, run});

}  // namespace
}  // namespace bs::app
