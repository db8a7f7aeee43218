// One case of a sweep in its folder OUT/cases/<id>/: a normal run directory (run/run.hpp) plus
//   done.json    the completion marker, written last: {"case", "scenario_digest"}; a case is done
//                only when it is present and its digest is that of the case's scenario now (a
//                changed sweep file or base scenario reruns the case)
//   failed.json  {"case", "exit_code", "error"} when the case failed (it is rerun next time)
// A case being run holds OUT/.locks/<id> (flock), so two sweeps never run one case at once.
#pragma once

#include <string>

#include "run/run.hpp"
#include "sweep/cases.hpp"

namespace bs::sweep {

enum class Status { done, failed, pending };
std::string status_name(Status s);  // "done", "failed", "pending"

struct CaseRecord {
  std::string id;
  Status status = Status::pending;
  int exit_code = 0;    // failed: 2 bad input, 3 model error, 4 internal error or crash
  std::string error;    // failed: the message; pending: why it is not done (if known)
  std::string summary;  // done: summary.json
};

// The state of a case from its folder.
CaseRecord read_case(const Sweep& sweep, const Case& c);

// Runs the case in this process (what a worker process does). The case's own failures (invalid
// value, model error, anything thrown) are recorded in failed.json and returned, not thrown.
// Throws InputError only when the case cannot be started (its lock is held by another process,
// the folder cannot be made).
CaseRecord run_case(const Sweep& sweep, const Case& c, run::Format format);

// Records a failure that the worker could not record itself (it crashed or was killed).
void record_failure(const Sweep& sweep, const Case& c, int exit_code, const std::string& error);

}  // namespace bs::sweep
