// Worker processes on this machine; see local_runner.hpp.
#include "sweep/local_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "core/interrupt.hpp"

extern char** environ;

namespace bs::sweep {

namespace {

double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// The environment of a worker: ours, plus OPENBLAS_NUM_THREADS=1 (unless set) and the parent's pid.
std::vector<std::string> worker_env() {
  std::vector<std::string> env;
  bool blas = false;
  for (char** e = environ; *e; ++e) {
    const std::string v(*e);
    if (v.rfind("BUOYSCOPE_SWEEP_PARENT=", 0) == 0) continue;
    if (v.rfind("OPENBLAS_NUM_THREADS=", 0) == 0) blas = true;
    env.push_back(v);
  }
  if (!blas) env.push_back("OPENBLAS_NUM_THREADS=1");
  env.push_back("BUOYSCOPE_SWEEP_PARENT=" + std::to_string(::getpid()));
  return env;
}

std::vector<char*> c_strings(std::vector<std::string>& v) {
  std::vector<char*> out;
  for (auto& s : v) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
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
  pid_t pid;
  std::size_t slot;  // index in todo
  double start;
};

pid_t spawn(const Sweep& sweep, const Case& c, const LocalOptions& opt,
            std::vector<std::string>& env_store) {
  const std::string dir = sweep.case_dir(c);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create folder (" + ec.message() + ")");
  const std::string log = dir + "/worker.log";
  std::vector<std::string> argv = opt.worker_argv;
  argv.push_back("--case");
  argv.push_back(c.id);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  // The worker's stderr: opened here with a few blocks reserved (size unchanged), so that its
  // error message fits even when the disk fills up during the case.
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0)
    throw InputError(log + ": cannot write (" + std::string(std::strerror(errno)) + ")");
  (void)::fallocate(log_fd, FALLOC_FL_KEEP_SIZE, 0, 16384);
  posix_spawn_file_actions_adddup2(&fa, log_fd, 2);
  posix_spawnattr_t at;
  posix_spawnattr_init(&at);
  sigset_t none, deflt;
  sigemptyset(&none);
  sigemptyset(&deflt);
  sigaddset(&deflt, SIGINT);
  sigaddset(&deflt, SIGTERM);
  posix_spawnattr_setsigmask(&at, &none);
  posix_spawnattr_setsigdefault(&at, &deflt);
  posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  auto args = c_strings(argv);
  auto envp = c_strings(env_store);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, argv[0].c_str(), &fa, &at, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&at);
  ::close(log_fd);
  if (err != 0) throw InputError(argv[0] + ": cannot start a worker (" + std::strerror(err) + ")");
  return pid;
}

// True when the file system of `dir` has no free block left for this user.
bool no_space_left(const std::string& dir) {
  struct statvfs fs {};
  return ::statvfs(dir.c_str(), &fs) == 0 && fs.f_bavail == 0;
}

// The record of a worker that ended with wait status `st`.
CaseRecord reap(const Sweep& sweep, const Case& c, int st, bool stopping) {
  const std::string log = sweep.case_dir(c) + "/worker.log";
  CaseRecord r = read_case(sweep, c);
  if (WIFEXITED(st) && WEXITSTATUS(st) == 0 && r.status == Status::done) {
    std::remove(log.c_str());
    return r;
  }
  if (WIFSIGNALED(st) && stopping) {
    r = CaseRecord{};
    r.id = c.id;
    r.error = "interrupted";
    return r;
  }
  if (WIFEXITED(st) && r.status == Status::failed) return r;  // the worker recorded it
  std::string why;
  if (WIFSIGNALED(st)) {
    const int sig = WTERMSIG(st);
    why = "worker killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  } else {
    why = "worker exited with status " + std::to_string(WEXITSTATUS(st)) +
          " without recording the case";
  }
  const std::string out = tail(log);
  if (!out.empty()) {
    why += ": " + out;
  } else if (no_space_left(sweep.case_dir(c))) {
    // Not even the worker's log could be written: say why the folder refuses writes.
    why += " (its error could not be written: " + std::string(std::strerror(ENOSPC)) + ")";
  }
  // A worker that ended with an input/model error's status keeps that kind; else internal.
  const int code = WIFEXITED(st) && (WEXITSTATUS(st) == kExitInput || WEXITSTATUS(st) == kExitModel)
                       ? WEXITSTATUS(st)
                       : kExitInternal;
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
  std::vector<std::string> env = worker_env();
  std::vector<Running> running;
  std::size_t next = 0;
  double last_tick = now_s();
  bool stopping = false;
  auto emit = [&](WorkerEvent e) {
    e.running = static_cast<int>(running.size());
    if (opt.on_event) opt.on_event(e);
  };
  // An error of the coordinator itself (e.g. a full disk while it records a failure) ends the
  // sweep, but only after the running workers have ended on their own: killed mid-write (their
  // parent-death signal) they would leave temporaries in their case folders.
  struct WaitForWorkers {
    std::vector<Running>& running;
    ~WaitForWorkers() {
      for (const auto& w : running) {
        int st = 0;
        while (::waitpid(w.pid, &st, 0) < 0 && errno == EINTR) {
        }
      }
    }
  } wait_for_workers{running};
  while (next < todo.size() || !running.empty()) {
    if (interrupt_requested() && !stopping) {
      stopping = true;
      result.interrupted = true;
      for (const auto& w : running) ::kill(w.pid, SIGTERM);
    }
    while (!stopping && next < todo.size() && static_cast<int>(running.size()) < opt.jobs) {
      const pid_t pid = spawn(sweep, *todo[next], opt, env);
      running.push_back({pid, next, now_s()});
      WorkerEvent e;
      e.kind = WorkerEvent::started;
      e.c = todo[next++];
      emit(e);
    }
    if (stopping) next = todo.size();
    bool reaped = false;
    for (std::size_t i = 0; i < running.size();) {
      int st = 0;
      const pid_t p = ::waitpid(running[i].pid, &st, WNOHANG);
      if (p == 0 || (p < 0 && errno == EINTR)) {
        ++i;
        continue;
      }
      const Running w = running[i];
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
      reaped = true;
      WorkerEvent e;
      e.kind = WorkerEvent::finished;
      e.c = todo[w.slot];
      e.wall_s = now_s() - w.start;
      if (p < 0) {
        record_failure(sweep, *e.c, kExitInternal,
                       std::string("lost the worker (") + std::strerror(errno) + ")");
        e.record = read_case(sweep, *e.c);
      } else {
        e.record = reap(sweep, *e.c, st, stopping || interrupt_requested());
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
