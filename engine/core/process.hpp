// Child processes, written once for every command that starts one: sweep workers
// (sweep/local_runner), `bem -j` workers, the explorer's `buoyscope render` child
// (app/render_launcher), the Python of `plot` in a build without scripting, and the mesh reader that
// parses a file in a forked child (geometry/mesh_io). A child starts with an argv, the environment
// of this process plus additions, stdin/stdout/stderr each inherited, on /dev/null, in a file, on a
// descriptor or captured through a pipe; SIGINT and SIGTERM at their default action and no signal
// blocked, so that a Ctrl-C or a SIGTERM forwarded to it ends it. Its end is decoded into an
// ExitStatus (exit code or signal). A Child that is destroyed while it runs is stopped (SIGTERM)
// and reaped, or only reaped (OnDrop::wait); it never becomes a zombie or an orphan of a failed
// caller.
#pragma once

#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace bs {

// The running program's file (/proc/self/exe), "" when unknown.
std::string executable_path();

// How a child ended: exited with `code`, or killed by `signal`.
struct ExitStatus {
  int code = -1;   // the exit code when it exited, else -1
  int signal = 0;  // the signal that killed it, else 0
  bool exited() const { return signal == 0; }
  bool signaled() const { return signal != 0; }
  bool ok() const { return exited() && code == 0; }
  // The shells' number: the exit code, or 128 + the signal.
  int shell_code() const { return signaled() ? 128 + signal : code; }
  // "exited with status 3" / "killed by signal 9 (Killed)".
  std::string describe() const;
  static ExitStatus from_wait_status(int status);
};

// Where one of the child's standard streams goes.
struct Redirect {
  enum Kind { inherit, null, file, fd, capture };
  Kind kind = inherit;
  std::string path;  // file: created or truncated (mode 0644)
  int descriptor = -1;
  static Redirect Inherit() { return {}; }
  static Redirect Null() { return {null, "", -1}; }
  static Redirect File(std::string p) { return {file, std::move(p), -1}; }
  // An open descriptor of the caller's (the caller keeps and closes it).
  static Redirect Fd(int d) { return {fd, "", d}; }
  // Into Child::output() (stdout and stderr both captured share one pipe, in the order written).
  static Redirect Capture() { return {capture, "", -1}; }
};

struct SpawnOptions {
  std::vector<std::string> argv;  // argv[0] is the program's path (not searched in PATH)
  // "NAME=VALUE" entries added to this process's environment (replacing a variable of that name).
  std::vector<std::string> env;
  Redirect in, out, err;
  // What the destructor does with a child still running: SIGTERM, then reap it (terminate), or
  // only reap it, waiting for it to end on its own (wait).
  enum class OnDrop { terminate, wait } on_drop = OnDrop::terminate;
};

// A child that could not be started: its program and the cause (errno). The message is
// "PROGRAM: cannot start (CAUSE)"; callers with their own wording catch it and use cause().
class SpawnError : public InputError {
 public:
  SpawnError(const std::string& program, int error);
  int error() const { return error_; }
  std::string cause() const;

 private:
  int error_;
};

class Child {
 public:
  Child() = default;
  ~Child();
  Child(Child&& o) noexcept;
  Child& operator=(Child&& o) noexcept;
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  bool running() const { return pid_ > 0 && !status_; }

  // Reads what the child wrote to its captured stream, waiting up to timeout_ms for the first
  // bytes (0: no wait, -1: until some arrive or the stream ends); appends to output(). True once
  // the stream has ended (or when nothing is captured).
  bool read_output(int timeout_ms = 0);
  const std::string& output() const { return output_; }
  std::string& output() { return output_; }

  // The status once the child has ended, without blocking (std::nullopt while it runs); reads
  // what is left of the captured stream when it has. std::system_error when it cannot be waited
  // for (it is no child of this process any more).
  std::optional<ExitStatus> try_wait();
  // Blocks until the child ends (reading the captured stream meanwhile) and returns its status.
  // With forward_interrupt, a SIGINT/SIGTERM to this process under an InterruptGuard
  // (core/interrupt.hpp) sends SIGTERM to the child, once, and the wait goes on until it ends.
  ExitStatus wait(bool forward_interrupt = false);
  // Sends `sig` to the child while it runs.
  void kill(int sig);

 private:
  friend Child spawn(const SpawnOptions& options);
  friend Child fork_call(const std::function<int(int)>& fn, const SpawnOptions& options);
  void drop();
  pid_t pid_ = -1;
  int capture_fd_ = -1;
  SpawnOptions::OnDrop on_drop_ = SpawnOptions::OnDrop::terminate;
  std::optional<ExitStatus> status_;
  std::string output_;
};

// Starts options.argv[0] with options.argv. Throws SpawnError when the program cannot be started
// (missing, not executable), InputError naming a redirect file that cannot be written.
Child spawn(const SpawnOptions& options);

// Runs fn in a forked copy of this process (no exec; stdout/flushed buffers are flushed first).
// fn gets the write end of a pipe whose read end is the child's captured stream (read_output(),
// output()); its return value is the child's exit code (an exception: kExitInternal). The child
// ends with _exit: no atexit handler or destructor of the parent's objects runs. The redirects
// of `options` apply (argv and env are ignored); a captured stdout/stderr is not allowed.
Child fork_call(const std::function<int(int)>& fn, const SpawnOptions& options = {});

// spawn(options), then wait(forward_interrupt): the status, with what was captured in *output.
ExitStatus run_process(const SpawnOptions& options, std::string* output = nullptr,
                       bool forward_interrupt = false);

}  // namespace bs
