// `buoyscope beach`: the numerical beach of the weak-scatterer BIM - the heaving hemisphere's
// radiated wave on the rings of the inner region, as CSV (engine/bim/studies.hpp run_beach).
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
    "Forced heave x3 = A r(t) sin(w t) (r: smooth ramp over 2 periods) of the hemisphere of\n"
    "radius R (centre on the calm waterline, topside 0.4 R) in calm deep water, w^2 = g ka / R,\n"
    "for --periods periods. Over the last period the ring mean of the free-surface elevation\n"
    "(its axisymmetric part) on every ring of the inner region at r >= 2 R is projected on\n"
    "e^{-i w t}. An outgoing wave alone is C H0^(1)(k r) there; a reflection from the beach\n"
    "adds C_in H0^(2)(k r), so a fit of the two gives the reflection coefficient, and the\n"
    "outgoing amplitude the radiated power P = 2 rho g |C|^2 c_g / k.\n"
    "CSV columns: ka,omega,k,amplitude (m),r (m),re,im (the complex ring amplitude, m),\n"
    "steps_per_period,unknowns,wall_s. Discretization from [hull] and [hydro.bim] of SCENARIO\n"
    "(or the defaults) and --set; --fit-periods is not used.\n";

int run(Args& args) {
  auto amp = args.number("--amplitude", 1e-9, 1e3);
  StudyArgs st = parse_study_args("beach", args);
  const double a = amp.value_or(0.02 * st.radius);
  const std::string header = "ka,omega,k,amplitude,r,re,im,steps_per_period,unknowns,wall_s\n";
  return run_study_values(
      "beach", st, header,
      "writes " + st.out + ", a row per ring for each of " + std::to_string(st.kas.size()) + " ka",
      [&](double ka, const bim::StudyConfig& c, std::string& rows) {
        const bim::BeachRings b = bim::run_beach(c, ka, a);
        char line[512];
        for (size_t q = 0; q < b.radius.size(); ++q) {
          std::snprintf(line, sizeof line, "%.6g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%d,%.3f\n", b.ka,
                        b.omega, b.k, b.amplitude, b.radius[q], b.ring_amplitude[q].real(),
                        b.ring_amplitude[q].imag(), b.steps_per_period, b.unknowns, b.wall_s);
          rows += line;
        }
        std::ostringstream msg;
        msg << "beach ka " << ka << ": " << b.radius.size() << " rings (" << b.unknowns
            << " unknowns, " << b.wall_s << " s)";
        return msg.str();
      });
}

Register reg(with_study_options(Command{
    "beach",
    "BIM numerical beach: the radiated wave of forced heave on the rings (CSV)",
    "[SCENARIO.toml]",
    kDescription,
    {{"--amplitude", "A", "heave amplitude, m (default 0.02 R)"}},
    run}));

}  // namespace
}  // namespace bs::app
