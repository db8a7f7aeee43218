// Child processes; see process.hpp.
#include "core/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <thread>

#include "core/interrupt.hpp"

extern char** environ;

namespace bs {

std::string executable_path() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

ExitStatus ExitStatus::from_wait_status(int status) {
  ExitStatus s;
  if (WIFSIGNALED(status)) {
    s.signal = WTERMSIG(status);
  } else {
    s.code = WEXITSTATUS(status);
  }
  return s;
}

std::string ExitStatus::describe() const {
  if (signaled())
    return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exited with status " + std::to_string(code);
}

SpawnError::SpawnError(const std::string& program, int error)
    : InputError(program + ": cannot start (" + std::strerror(error) + ")"), error_(error) {}

std::string SpawnError::cause() const {
  return std::strerror(error_);
}

namespace {

// The parent's side of the three redirects: files opened, the capture pipe made. Descriptors are
// closed when it ends (after the child has its copies).
struct Streams {
  int fds[3] = {-1, -1, -1};  // what the child's 0, 1, 2 become (-1: inherited)
  int owned[3] = {-1, -1, -1};
  int pipe_read = -1, pipe_write = -1;
  bool null[3] = {false, false, false};

  Streams(const SpawnOptions& o, bool allow_capture) {
    const Redirect* r[3] = {&o.in, &o.out, &o.err};
    for (int i = 0; i < 3; ++i) {
      switch (r[i]->kind) {
        case Redirect::inherit:
          break;
        case Redirect::null:
          null[i] = true;
          break;
        case Redirect::file: {
          const int fd =
              ::open(r[i]->path.c_str(),
                     (i == 0 ? O_RDONLY : O_WRONLY | O_CREAT | O_TRUNC) | O_CLOEXEC, 0644);
          if (fd < 0)
            throw InputError(r[i]->path + ": cannot " + (i == 0 ? "read" : "write") + " (" +
                             std::strerror(errno) + ")");
          owned[i] = fds[i] = fd;
          break;
        }
        case Redirect::fd:
          fds[i] = r[i]->descriptor;
          break;
        case Redirect::capture:
          if (!allow_capture || i == 0)
            throw std::logic_error("process: only stdout/stderr of a spawned child are captured");
          if (pipe_write < 0) {
            int p[2];
            if (::pipe2(p, O_CLOEXEC) != 0)
              throw std::system_error(errno, std::generic_category(), "process: pipe");
            pipe_read = p[0];
            pipe_write = p[1];
          }
          fds[i] = pipe_write;
          break;
      }
    }
  }
  ~Streams() {
    for (int fd : owned)
      if (fd >= 0) ::close(fd);
    if (pipe_write >= 0) ::close(pipe_write);
    if (pipe_read >= 0) ::close(pipe_read);
  }
  // The read end of the capture pipe, handed to the Child (non-blocking).
  int take_pipe() {
    const int fd = pipe_read;
    pipe_read = -1;
    if (fd >= 0) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    return fd;
  }
};

// ours + additions (an addition replaces the variable of its name).
std::vector<std::string> child_env(const std::vector<std::string>& add) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string v(*e);
    const std::string name = v.substr(0, v.find('=') + 1);
    bool replaced = false;
    for (const auto& a : add) replaced = replaced || a.rfind(name, 0) == 0;
    if (!replaced) env.push_back(v);
  }
  env.insert(env.end(), add.begin(), add.end());
  return env;
}

std::vector<char*> c_strings(std::vector<std::string>& v) {
  std::vector<char*> out;
  for (auto& s : v) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

void reap(pid_t pid, int& status) {
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::system_error(errno, std::generic_category(), "waitpid");
  }
}

}  // namespace

Child::~Child() {
  drop();
}

Child::Child(Child&& o) noexcept
    : pid_(o.pid_),
      capture_fd_(o.capture_fd_),
      on_drop_(o.on_drop_),
      status_(o.status_),
      output_(std::move(o.output_)) {
  o.pid_ = -1;
  o.capture_fd_ = -1;
}

Child& Child::operator=(Child&& o) noexcept {
  if (this != &o) {
    drop();
    pid_ = o.pid_;
    capture_fd_ = o.capture_fd_;
    on_drop_ = o.on_drop_;
    status_ = o.status_;
    output_ = std::move(o.output_);
    o.pid_ = -1;
    o.capture_fd_ = -1;
  }
  return *this;
}

void Child::drop() {
  if (running()) {
    if (on_drop_ == SpawnOptions::OnDrop::terminate) ::kill(pid_, SIGTERM);
    int st = 0;
    while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
  }
  if (capture_fd_ >= 0) ::close(capture_fd_);
  capture_fd_ = -1;
  pid_ = -1;
}

bool Child::read_output(int timeout_ms) {
  if (capture_fd_ < 0) return true;
  pollfd p{capture_fd_, POLLIN, 0};
  if (timeout_ms != 0 && ::poll(&p, 1, timeout_ms) <= 0) return false;  // nothing yet, EINTR
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(capture_fd_, buf, sizeof buf);
    if (n > 0) {
      output_.append(buf, static_cast<size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) return false;
    ::close(capture_fd_);  // 0: every writer closed it; or an error: nothing more comes
    capture_fd_ = -1;
    return true;
  }
}

std::optional<ExitStatus> Child::try_wait() {
  if (status_ || pid_ <= 0) return status_;
  int st = 0;
  const pid_t r = ::waitpid(pid_, &st, WNOHANG);
  if (r == 0 || (r < 0 && errno == EINTR)) return std::nullopt;
  if (r < 0) throw std::system_error(errno, std::generic_category(), "waitpid");
  status_ = ExitStatus::from_wait_status(st);
  read_output(0);  // what it wrote before it ended
  return status_;
}

ExitStatus Child::wait(bool forward_interrupt) {
  if (status_) return *status_;
  if (pid_ <= 0) throw std::logic_error("Child::wait: no child");
  bool forwarded = false;
  auto forward = [&] {
    if (forward_interrupt && !forwarded && interrupt_requested()) {
      forwarded = true;
      ::kill(pid_, SIGTERM);
    }
  };
  if (!forward_interrupt) {
    while (!read_output(-1)) {
    }
    int st = 0;
    reap(pid_, st);
    status_ = ExitStatus::from_wait_status(st);
    return *status_;
  }
  for (;;) {
    forward();
    if (auto s = try_wait()) return *s;
    if (capture_fd_ >= 0)
      read_output(20);
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void Child::kill(int sig) {
  if (running()) ::kill(pid_, sig);
}

Child spawn(const SpawnOptions& o) {
  if (o.argv.empty()) throw std::logic_error("spawn: empty argv");
  Streams s(o, true);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  for (int i = 0; i < 3; ++i) {
    if (s.null[i])
      posix_spawn_file_actions_addopen(&fa, i, "/dev/null", i == 0 ? O_RDONLY : O_WRONLY, 0);
    else if (s.fds[i] >= 0)
      posix_spawn_file_actions_adddup2(&fa, s.fds[i], i);
  }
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
  std::vector<std::string> argv = o.argv, env = child_env(o.env);
  auto args = c_strings(argv);
  auto envp = c_strings(env);
  pid_t pid = -1;
  const int err = ::posix_spawn(&pid, argv[0].c_str(), &fa, &at, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&at);
  if (err != 0) throw SpawnError(argv[0], err);
  Child c;
  c.pid_ = pid;
  c.on_drop_ = o.on_drop;
  c.capture_fd_ = s.take_pipe();
  return c;
}

Child fork_call(const std::function<int(int)>& fn, const SpawnOptions& o) {
  Streams s(o, false);
  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0)
    throw std::system_error(errno, std::generic_category(), "process: pipe");
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(p[0]);
    ::close(p[1]);
    throw SpawnError("fork", err);
  }
  if (pid == 0) {
    ::close(p[0]);
    for (int i = 0; i < 3; ++i) {
      if (s.null[i]) {
        const int fd = ::open("/dev/null", i == 0 ? O_RDONLY : O_WRONLY);
        if (fd >= 0 && fd != i) {
          ::dup2(fd, i);
          ::close(fd);
        }
      } else if (s.fds[i] >= 0) {
        ::dup2(s.fds[i], i);
      }
    }
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    int rc = kExitInternal;
    try {
      rc = fn(p[1]);
    } catch (...) {
    }
    ::_exit(rc);  // no atexit handlers or destructors of the parent's objects
  }
  ::close(p[1]);
  ::fcntl(p[0], F_SETFL, ::fcntl(p[0], F_GETFL) | O_NONBLOCK);
  Child c;
  c.pid_ = pid;
  c.on_drop_ = o.on_drop;
  c.capture_fd_ = p[0];
  return c;
}

ExitStatus run_process(const SpawnOptions& options, std::string* output, bool forward_interrupt) {
  Child c = spawn(options);
  const ExitStatus s = c.wait(forward_interrupt);
  if (output) *output = std::move(c.output());
  return s;
}

}  // namespace bs
