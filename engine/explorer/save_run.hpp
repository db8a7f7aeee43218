// Save recording of the explorer's live scenario: what the worker has computed written as a run
// folder, like `simulate --record` (time series, summary.json with the live changes, the
// resolved scenario, frames.bsrec, run.manifest), so `explore` and `render` open it.
#pragma once

#include <string>

#include "core/json_fwd.hpp"
#include "session/session.hpp"

namespace bs::ui {

// The live changes since the last reset (the run restarted then), summary.json's member
// "explorer_changes": an array of {"t", "key", "value"}, each applied at its time t, so the saved
// run is described exactly (the value as the scenario file writes it: "linear" in TOML quotes).
Json explorer_changes(const Session& s);

// Writes the computed run of s (on its worker) into `dir`, each file through core/atomic_file;
// returns the status line ("saved the run to DIR (t = 0 - T s, N frames)"). Throws InputError
// when nothing is computed yet or a file cannot be written.
std::string save_live_run(const Session& s, const std::string& dir);

}  // namespace bs::ui
