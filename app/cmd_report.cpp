// `buoyscope report dissertation --tier smoke|quick|full --out DIR`: the dissertation's studies
// rerun and written up as a self-contained HTML report, by the shipped script
// scripts/report_dissertation.py in the embedded interpreter (the same as `buoyscope script
// assets/scripts/report_dissertation.py ...`).
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/resources.hpp"

#ifdef HAVE_BUOYSCOPE_SCRIPT
#include "script/host.hpp"
#endif

namespace bs::app {
namespace {

const char* kDescription =
    "Reruns J. G. Bretl's (2009) studies with this code and writes DIR/index.html (plain HTML,\n"
    "relative links, no network), DIR/report.json (every number of the page), DIR/plots/,\n"
    "DIR/frames/, DIR/videos/ and DIR/sweeps/ (the sweep files and their case folders; a rerun\n"
    "reuses the cases that are done). Tiers: smoke (seconds: one short case per section, to check\n"
    "the pipeline - its numbers mean nothing, and the page says so), quick (minutes on 2 cores:\n"
    "the fast models, coarse grids), full (hours: the shipped sweep grids, the weak-scatterer\n"
    "where the dissertation used it). REPORT is the report's name: dissertation (the only one).\n"
    "The script is scripts/report_dissertation.py of buoyscope's shipped files.\n";

int run(Args& args) {
  const std::string name = args.positional("REPORT (dissertation)");
  const auto out = args.value("--out");
  const auto tier = args.value("--tier");
  const auto jobs = args.integer("-j", 1, 1024);
  const auto sections = args.value("--sections");
  const auto part = args.value("--part");
  args.finish();
  if (name != "dissertation")
    throw InputError("report " + name + ": unknown report; allowed: dissertation");
  if (!out) throw InputError("report needs --out DIR (see buoyscope report --help)");
  const std::string t = tier.value_or("quick");
  if (t != "smoke" && t != "quick" && t != "full")
    throw InputError("--tier " + t + ": allowed: smoke, quick, full");
  std::vector<std::string> argv = {"--out", *out, "--tier", t};
  if (jobs) argv.insert(argv.end(), {"-j", std::to_string(*jobs)});
  if (sections) argv.insert(argv.end(), {"--sections", *sections});
  if (part) argv.insert(argv.end(), {"--part", *part});
#ifdef HAVE_BUOYSCOPE_SCRIPT
  script::Host host;
  return host.run_file(resource_path("scripts/report_dissertation.py"), argv);
#else
  throw InputError(
      "report needs a build with Python scripting (pybind11-dev and python3-dev at configure "
      "time)");
#endif
}

Register reg({"report",
              "the dissertation regenerated: its studies rerun, an HTML report",
              "dissertation",
              kDescription,
              {{"--out", "DIR", "the report's folder (required)"},
               {"--tier", "T", "smoke, quick (default) or full"},
               {"-j", "N", "sweep workers at once (default 2)"},
               {"--sections", "LIST",
                "comma-separated section ids to build (s1 ... s8; default all)"},
               {"--part", "K/M",
                "run share K of M of every sweep's cases (a long tier over several sittings)"}},
              run});

}  // namespace
}  // namespace bs::app
