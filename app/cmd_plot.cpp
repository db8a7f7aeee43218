// `buoyscope plot DIR [--out FOLDER]`: the standard figures of a run folder, or of a sweep folder
// (sweep.csv), as PNG and PDF, drawn by the shipped script scripts/plot_run.py (matplotlib) in
// the embedded interpreter, or with /usr/bin/python3 in a build without scripting.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/resources.hpp"
#ifndef HAVE_BUOYSCOPE_SCRIPT
#include "core/process.hpp"
#endif

#ifdef HAVE_BUOYSCOPE_SCRIPT
#include "script/host.hpp"
#endif

namespace bs::app {
namespace {

const char* kDescription =
    "Draws the standard figures of DIR as PNG and PDF into FOLDER (default DIR/plots):\n"
    "  a run folder (buoyscope simulate): motions (heave, roll, pitch, yaw), surge (with the\n"
    "    drift fit over the analysis window), pendulum (angle, rate), pto (clutch torque, PTO\n"
    "    power and its window mean, absorbed energy), waves (elevation at the hull; for an\n"
    "    irregular sea its Welch spectrum against the target), energy (the energy balance);\n"
    "  a sweep folder (DIR/sweep.csv with columns case, status, the axis keys and the summary\n"
    "    scalars; done, failed or pending): each summary scalar that varies over the finished\n"
    "    cases against the first axis, one line per value of a second axis (or per replica of\n"
    "    a perturbation sweep), the failed cases named in the title.\n"
    "Axes are labelled with their units. The script is scripts/plot_run.py of buoyscope's\n"
    "shipped files (matplotlib, numpy); it runs in the embedded interpreter.\n";

int run(Args& args) {
  const auto out = args.value("--out");
  const auto columns = args.value("--columns");
  const std::string dir = args.positional("DIR");
  args.finish();
  if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": no such folder");
  const std::string script = resource_path("scripts/plot_run.py");
  std::vector<std::string> argv = {dir};
  if (out) argv.insert(argv.end(), {"--out", *out});
  if (columns) argv.insert(argv.end(), {"--columns", *columns});
#ifdef HAVE_BUOYSCOPE_SCRIPT
  script::Host host;
  return host.run_file(script, argv);
#else
  SpawnOptions o;
  o.argv = {"/usr/bin/python3", script};
  o.argv.insert(o.argv.end(), argv.begin(), argv.end());
  ExitStatus status;
  try {
    status = run_process(o);
  } catch (const SpawnError&) {
    throw InputError("plot needs /usr/bin/python3 with numpy and matplotlib");
  }
  return status.exited() ? status.code : kExitFailure;
#endif
}

Register reg({"plot",
              "standard figures of a run or a sweep (PNG and PDF, matplotlib)",
              "DIR",
              kDescription,
              {{"--out", "FOLDER", "folder of the figures (default DIR/plots)"},
               {"--columns", "LIST",
                "sweep: the summary columns to draw, comma-separated (default: every summary "
                "scalar that varies)"}},
              run});

}  // namespace
}  // namespace bs::app
