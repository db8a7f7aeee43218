// `buoyscope golden check|update LIST.toml`: golden-image checks of scenes (format in
// engine/capture/golden.hpp). The project's own baselines live in tests/golden/.
#ifdef HAVE_BUOYSCOPE_CAPTURE
#include <iostream>

#include "capture/golden.hpp"
#include "commands.hpp"
#include "core/error.hpp"

namespace bs::app {
namespace {

const char* kDescription =
    "Renders every case of LIST.toml (scenario, times, cameras, size, set overrides, then the\n"
    "command's --set overrides: e.g. --set render.backend=egl checks the same baselines with\n"
    "another renderer) and\n"
    "  check:  compares each image with <baselines>/<name>.png: RMS over RGB (0-255) <= 2.0 and\n"
    "          at most 0.2 % of the pixels off by more than 32 levels (per-case 'tolerance');\n"
    "          a failing case writes actual.png, diff.png (|difference| x 10, magenta = off\n"
    "          pixels) and baseline.png to DIR/<name>/ (default captures/test-output).\n"
    "          Exit status 1 when any case fails or has no baseline.\n"
    "  update: writes the baselines. Look at every image before committing it.\n\n"
    "LIST.toml:\n"
    "  baselines = \".\"\n"
    "  [[case]]\n"
    "  name = \"default-t0\"\n"
    "  scenario = \"../../assets/scenarios/default.toml\"   # relative to LIST.toml\n"
    "  times = [0.0]\n"
    "  cameras = [\"three-quarter\"]\n"
    "  width = 480\n"
    "  height = 270\n"
    "  set = [\"render.hud=false\"]\n";

int run(Args& args) {
  auto only = args.values("--only");
  auto out = args.value("--out");
  const auto sets = args.values("--set");
  std::string mode = args.positional("check|update");
  std::string list_path = args.positional("LIST.toml");
  args.finish();
  if (mode != "check" && mode != "update")
    throw InputError("first argument must be check or update, got '" + mode + "'");
  auto list = capture::load_golden_list(list_path);
  // --set applies to every case, after the case's own overrides.
  for (auto& shot : list.shots) shot.sets.insert(shot.sets.end(), sets.begin(), sets.end());
  const auto results =
      capture::run_golden(list, mode, only, out ? *out : std::string("captures/test-output"));
  int failed = 0;
  for (const auto& r : results) {
    if (mode == "update") {
      std::cout << "updated " << list.baselines << "/" << r.name << ".png\n";
      continue;
    }
    if (r.missing)
      std::cout << "MISSING " << r.name << ": no baseline (run `buoyscope golden update`); "
                << "rendered image: " << r.images_dir << "/actual.png\n";
    else if (r.passed)
      std::cout << "ok      " << r.name << ": " << r.result.summary() << "\n";
    else
      std::cout << "FAILED  " << r.name << ": " << r.result.summary()
                << "; images: " << r.images_dir << "/" << (r.result.size_match ? "diff.png, " : "")
                << "actual.png, baseline.png\n";
    if (!r.passed) ++failed;
  }
  if (mode == "update")
    std::cout << "look at every updated image before committing it\n";
  else
    std::cout << results.size() - failed << " of " << results.size() << " match\n";
  return failed ? kExitFailure : kExitOk;
}

Register reg({"golden",
              "check or update golden images of scenes",
              "check|update LIST.toml",
              kDescription,
              {{"--only", "NAME", "only the case NAME", true},
               {"--out", "DIR", "where failing cases write their images (captures/test-output)"},
               set_option()},
              run});

}  // namespace
}  // namespace bs::app
#endif  // HAVE_BUOYSCOPE_CAPTURE
