// Worker processes on this machine; see local_runner.hpp.
#include "sweep/local_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/process.hpp"

namespace bs::sweep {

namespace {

double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// The environment of a worker: ours, plus OPENBLAS_NUM_THREADS=1 (unless set) and the parent's pid.
std::vector<std::string> worker_env() {
  std::vector<std::string> env;
  if (!std::getenv("OPENBLAS_NUM_THREADS")) env.push_back("OPENBLAS_NUM_THREADS=1");
  env.push_back("BUOYSCOPE_SWEEP_PARENT=" + std::to_string(::getpid()));
  return env;
}

std::string tail(const std::string& path, std::size_t max = 2000) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  if (s.size() > max) s = "..." + s.substr(s.size() - max);
  return s;
}

struct Running {
  Child child;
  std::size_t slot;  // index in todo
  double start;
};

Child spawn_worker(const Sweep& sweep, const Case& c, const LocalOptions& opt,
                   const std::vector<std::string>& env) {
  const std::string dir = sweep.case_dir(c);
  make_dir(dir, "folder");
  const std::string log = dir + "/worker.log";
  SpawnOptions so;
  so.argv = opt.worker_argv;
  so.argv.push_back("--case");
  so.argv.push_back(c.id);
  so.env = env;
  so.in = Redirect::Null();
  so.out = Redirect::Null();
  // The worker's stderr: opened here with a few blocks reserved (size unchanged), so that its
  // error message fits even when the disk fills up during the case.
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0)
    throw InputError(log + ": cannot write (" + std::string(std::strerror(errno)) + ")");
  (void)::fallocate(log_fd, FALLOC_FL_KEEP_SIZE, 0, 16384);
  so.err = Redirect::Fd(log_fd);
  // An error of the coordinator itself (e.g. a full disk while it records a failure) ends the
  // sweep, but only after the running workers have ended on their own: killed mid-write (their
  // parent-death signal) they would leave temporaries in their case folders.
  so.on_drop = SpawnOptions::OnDrop::wait;
  try {
    Child child = spawn(so);
    ::close(log_fd);
    return child;
  } catch (const SpawnError& e) {
    ::close(log_fd);
    throw InputError(so.argv[0] + ": cannot start a worker (" + e.cause() + ")");
  }
}

// True when the file system of `dir` has no free block left for this user.
bool no_space_left(const std::string& dir) {
  struct statvfs fs {};
  return ::statvfs(dir.c_str(), &fs) == 0 && fs.f_bavail == 0;
}

// The record of a worker that ended with wait status `st`.
CaseRecord reap(const Sweep& sweep, const Case& c, const ExitStatus& st, bool stopping) {
  const std::string log = sweep.case_dir(c) + "/worker.log";
  CaseRecord r = read_case(sweep, c);
  // A worker stopped by the interrupt after its done.json (written last, atomically) has
  // finished its case: it is done, not pending.
  if ((st.ok() || (st.signaled() && stopping)) && r.status == Status::done) {
    std::remove(log.c_str());
    return r;
  }
  if (st.signaled() && stopping) {
    r = CaseRecord{};
    r.id = c.id;
    r.error = "interrupted";
    return r;
  }
  if (st.exited() && r.status == Status::failed) return r;  // the worker recorded it
  std::string why = "worker " + st.describe();
  if (st.exited()) why += " without recording the case";
  const std::string out = tail(log);
  if (!out.empty()) {
    why += ": " + out;
  } else if (no_space_left(sweep.case_dir(c))) {
    // Not even the worker's log could be written: say why the folder refuses writes.
    why += " (its error could not be written: " + std::string(std::strerror(ENOSPC)) + ")";
  }
  // A worker that ended with an input/model error's status keeps that kind; else internal.
  const int code =
      st.exited() && (st.code == kExitInput || st.code == kExitModel) ? st.code : kExitInternal;
  record_failure(sweep, c, code, why);
  return read_case(sweep, c);
}

}  // namespace

LocalResult run_local(const Sweep& sweep, const std::vector<const Case*>& todo,
                      const LocalOptions& opt) {
  LocalResult result;
  result.records.resize(todo.size());
  if (todo.empty()) return result;
  if (opt.worker_argv.empty()) throw std::logic_error("run_local: no worker command");
  InterruptGuard signals;  // Ctrl-C / SIGTERM: stop the workers, keep the finished cases
  const std::vector<std::string> env = worker_env();
  // With an error of the coordinator, each Child waits for its worker to end (OnDrop::wait).
  std::vector<Running> running;
  std::size_t next = 0;
  double last_tick = now_s();
  bool stopping = false;
  auto emit = [&](WorkerEvent e) {
    e.running = static_cast<int>(running.size());
    if (opt.on_event) opt.on_event(e);
  };
  while (next < todo.size() || !running.empty()) {
    if (interrupt_requested() && !stopping) {
      stopping = true;
      result.interrupted = true;
      for (auto& w : running) w.child.kill(SIGTERM);
    }
    while (!stopping && next < todo.size() && static_cast<int>(running.size()) < opt.jobs) {
      running.push_back({spawn_worker(sweep, *todo[next], opt, env), next, now_s()});
      WorkerEvent e;
      e.kind = WorkerEvent::started;
      e.c = todo[next++];
      emit(e);
    }
    if (stopping) next = todo.size();
    bool reaped = false;
    for (std::size_t i = 0; i < running.size();) {
      std::optional<ExitStatus> st;
      std::string lost;
      try {
        st = running[i].child.try_wait();
      } catch (const std::system_error& err) {
        lost = err.code().message();
      }
      if (!st && lost.empty()) {
        ++i;
        continue;
      }
      const Running w = std::move(running[i]);
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
      reaped = true;
      WorkerEvent e;
      e.kind = WorkerEvent::finished;
      e.c = todo[w.slot];
      e.wall_s = now_s() - w.start;
      if (!st) {
        record_failure(sweep, *e.c, kExitInternal, "lost the worker (" + lost + ")");
        e.record = read_case(sweep, *e.c);
      } else {
        e.record = reap(sweep, *e.c, *st, stopping || interrupt_requested());
      }
      result.records[w.slot] = e.record;
      emit(e);
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (now_s() - last_tick > 0.5) {
      last_tick = now_s();
      emit(WorkerEvent{});
    }
  }
  for (std::size_t i = 0; i < todo.size(); ++i)
    if (result.records[i].id.empty()) {
      result.records[i].id = todo[i]->id;
      result.records[i].error = "not started (interrupted)";
    }
  return result;
}

}  // namespace bs::sweep
