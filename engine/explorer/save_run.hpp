// Save recording of the explorer's live scenario: what the worker has computed written as a run
// folder, like `simulate --record` (time series, summary.json with the live changes, the
// resolved scenario, frames.bsrec, run.manifest), so `explore` and `render` open it.
#pragma once

#include <string>

#include "session/session.hpp"

namespace bs::ui {

// The live changes since the last reset (the run restarted then) as summary.json's member
// "explorer_changes": each applied at its time t, so the saved run is described exactly.
std::string changes_json(const Session& s);

// Writes the computed run of s (on its worker) into `dir`, each file through core/atomic_file;
// returns the status line ("saved the run to DIR (t = 0 - T s, N frames)"). Throws InputError
// when nothing is computed yet or a file cannot be written.
std::string save_live_run(const Session& s, const std::string& dir);

}  // namespace bs::ui
