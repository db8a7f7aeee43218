// `buoyscope script FILE.py [args]`: run a Python script headless with the `buoyscope` module
// built in (pre-imported as `buoyscope` and `bs`). Exit code: the script's (SystemExit), 1 for
// an uncaught exception (traceback with file and line on stderr), 2 for an uncaught
// buoyscope.InputError or a missing script.
#include <iostream>

#include "commands.hpp"
#include "core/error.hpp"

#ifdef HAVE_BUOYSCOPE_SCRIPT
#include "script/host.hpp"
#endif

namespace bs::app {
namespace {

const char* kDescription =
    "Runs FILE.py headless in buoyscope's embedded Python 3 (Debian's /usr/bin/python3\n"
    "libraries, numpy and matplotlib included) with the `buoyscope` module pre-imported as\n"
    "`buoyscope` and `bs`; sys.argv = [FILE.py, ARGS...] (everything after FILE.py, --help\n"
    "included, goes to the script). The same module is importable from plain Python:\n"
    "PYTHONPATH=build/python /usr/bin/python3 FILE.py.\n\n"
    "An uncaught exception prints the traceback (file and line) and exits 1; a\n"
    "buoyscope.InputError (e.g. a parameter out of range) prints FILE.py:LINE: error: MESSAGE\n"
    "and exits 2, a buoyscope.ModelError (a model that cannot go on) FILE.py:LINE: model\n"
    "error: MESSAGE and exits 3; sys.exit(N) exits N. Files the\n"
    "script wrote before the error are kept. Examples: assets/scripts/report_frames.py,\n"
    "assets/scripts/torque_sweep.py.\n";

int run(Args& args) {
  std::vector<std::string> argv = args.rest();
  if (argv.empty()) throw InputError("missing FILE.py (see buoyscope script --help)");
  const std::string file = argv[0];
  std::vector<std::string> rest(argv.begin() + 1, argv.end());
#ifdef HAVE_BUOYSCOPE_SCRIPT
  script::Host host;
  return host.run_file(file, rest);
#else
  (void)rest;
  throw InputError(
      "this build has no Python scripting (pybind11-dev/python3-dev were missing "
      "at configure time)");
#endif
}

Register reg({"script",
              "run a Python script headless (buoyscope module pre-imported)",
              "FILE.py [ARGS...]",
              kDescription,
              {},
              run,
              true});

}  // namespace
}  // namespace bs::app
