// `buoyscope hump`: the free surface of the weak-scatterer BIM alone - an initial Gaussian hump
// spreading in calm deep water (the linear Cauchy-Poisson problem), as CSV
// (engine/bim/studies.hpp run_hump).
#include <cstdio>
#include <iostream>
#include <sstream>

#include "bim/studies.hpp"
#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/params.hpp"
#include "study_args.hpp"

namespace bs::app {
namespace {

const char* kDescription =
    "Free surface only (no body), calm deep water: eta(r, 0) = A exp(-r^2 / s^2), phi = 0, on a\n"
    "cartesian grid of --spacing (inner region to 1.5 m, beach 1.0 m, growth 1.1, damping\n"
    "4 1/s; the desingularization of hydro.bim.desing_* from --set), stepped at --dt. Writes\n"
    "probe,r,t,eta: the elevation at the grid nodes nearest to the points (r, 0) of --probes\n"
    "(r: the node's distance from the centre, m) at every step. The linear reference is the\n"
    "Cauchy-Poisson integral eta = A s^2 / 2 int k exp(-k^2 s^2 / 4) J0(k r) cos(sqrt(g k) t) "
    "dk.\n"
    "Ctrl-C (or SIGTERM) stops the run within 1 % of its steps: the CSV holds the steps done\n"
    "(the rows a shorter --duration writes; nothing is written before the first step), a line\n"
    "says how far it got, exit status 130.\n";

// probe,r,t,eta: every probe at every sampled step.
std::string hump_csv(const bim::HumpSamples& h) {
  std::ostringstream csv;
  csv << "probe,r,t,eta\n";
  char line[128];
  for (size_t q = 0; q < h.radius.size(); ++q)
    for (size_t n = 0; n < h.t.size(); ++n) {
      std::snprintf(line, sizeof line, "%zu,%.9g,%.9g,%.9g\n", q, h.radius[q], h.t[n], h.eta[q][n]);
      csv << line;
    }
  return csv.str();
}

int run(Args& args) {
  auto sets = args.values("--set");
  auto out = args.value("--out");
  const double duration = args.number("--duration", 0.0, 100.0).value_or(1.2);
  const double dt = args.number("--dt", 1e-4, 1.0).value_or(0.02);
  const double amp = args.number("--amplitude", 1e-6, 1.0).value_or(0.01);
  const double width = args.number("--width", 0.05, 1.0).value_or(0.4);
  const double spacing = args.number("--spacing", 0.02, 0.5).value_or(0.1);
  const auto probes = number_list("--probes", args.value("--probes").value_or("0,0.3,0.6"), 0, 1.5,
                                  false, "a comma-separated list of radii in [0, 1.5] m");
  const ProgressMode pmode = progress_mode(args);
  args.finish();
  if (!out) throw InputError("hump: --out F.csv is required");
  Scenario p;
  for (const auto& a : sets) p.apply_override(a);
  bim::GridSpec gs;
  gs.spacing = spacing;
  gs.inner_half = 1.5;
  gs.beach_width = 1.0;
  gs.stretch = 1.1;
  gs.damping_peak = 4.0;
  gs.ld = p.real("hydro.bim.desing_ld");
  gs.alpha = p.real("hydro.bim.desing_alpha");
  gs.ref = p.real("hydro.bim.desing_ref");
  InterruptGuard signals;  // Ctrl-C: stop at the next progress call, keep the steps done
  Progress progress("hump", 1.0, pmode, "");
  bim::HumpSamples h;
  try {
    bim::run_hump(h, gs, amp, width, dt, duration, probes, [&](double done, double total) {
      progress.update(total > 0 ? done / total : 1.0);
      stop_if_interrupted();  // after the step done (kept)
    });
  } catch (const StudyInterrupted&) {
    progress.stop();
    const std::size_t done = h.t.empty() ? 0 : h.t.size() - 1;  // t = 0, then one per step
    char at[64];
    std::snprintf(at, sizeof at, "at t %.6g s", h.t.empty() ? 0.0 : h.t.back());
    if (done > 0) write_file_atomic(*out, hump_csv(h));
    report_interrupted("hump", at, of_text(done, static_cast<std::size_t>(h.steps), "steps"),
                       done > 0 ? "wrote " + *out + " with their rows" : "");
    return kExitInterrupted;
  }
  progress.finish();
  write_file_atomic(*out, hump_csv(h));
  std::cerr << "wrote " << *out << " (" << h.radius.size() << " probes, " << h.t.size()
            << " steps)\n";
  return 0;
}

Register reg({"hump",
              "BIM free surface alone: a Gaussian hump spreading (Cauchy-Poisson), CSV",
              "",
              kDescription,
              {set_option(),
               {"--out", "F.csv", "output CSV (required)"},
               {"--duration", "T", "simulated time, s (default 1.2)"},
               {"--dt", "DT", "time step, s (default 0.02)"},
               {"--amplitude", "A", "hump height, m (default 0.01)"},
               {"--width", "S", "hump width s, m (default 0.4)"},
               {"--spacing", "H", "grid spacing of the inner region, m (default 0.1)"},
               {"--probes", "R,R,...", "probe radii, m (default 0,0.3,0.6)"},
               progress_option()},
              run});

}  // namespace
}  // namespace bs::app
