// The program's provenance - version, the git commit it was built from ("-dirty" with
// uncommitted changes), build type - for the files a run writes (summary.json, run.h5,
// run.manifest, the resolved scenario's header, sweep tables, the report). No date: a rerun of
// the same build stays byte-identical.
#pragma once

#include <string>

namespace bs {

struct Provenance {
  std::string program = "buoyscope";
  std::string version, commit, build_type;
};

const Provenance& provenance();
// "buoyscope 0.9.0 (commit 1a2b3c4d5e6f, Release)"
std::string provenance_line();

}  // namespace bs
