// Running cases on this machine, each in a worker process of its own (a crash, an abort or the
// OOM killer ends that case only): at most `jobs` workers at once, in case order. A worker is
// `worker_argv` + "--case ID" (the app passes `buoyscope sweep SPEC --out DIR`), with stdin and
// stdout on /dev/null and stderr in OUT/cases/<id>/worker.log (removed when the case is done),
// OPENBLAS_NUM_THREADS=1 unless set (parallelism is across cases, and the BLAS results do not
// depend on the number of workers), and BUOYSCOPE_SWEEP_PARENT=<pid>: the worker dies with this
// process (sweep/worker.hpp).
//
// SIGINT/SIGTERM stop the sweep: no new worker starts, running ones are terminated and their
// cases stay pending (a rerun resumes).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sweep/case_run.hpp"

namespace bs::sweep {

struct WorkerEvent {
  enum Kind { started, finished, tick } kind = tick;
  const Case* c = nullptr;  // started / finished
  CaseRecord record;        // finished
  double wall_s = 0;        // finished: the worker's wall time
  int running = 0;          // workers running after this event
};

struct LocalOptions {
  int jobs = 1;
  std::vector<std::string> worker_argv;
  std::function<void(const WorkerEvent&)> on_event;  // may be empty
};

struct LocalResult {
  std::vector<CaseRecord> records;  // one per case of `todo`, same order
  bool interrupted = false;
};

LocalResult run_local(const Sweep& sweep, const std::vector<const Case*>& todo,
                      const LocalOptions& options);

}  // namespace bs::sweep
