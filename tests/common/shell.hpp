// Shell helpers shared by the test layers that run commands: output (stdout + stderr) and exit
// status of a shell command, and ffprobe's summary of a video's first stream.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace bs::test {

struct ShellResult {
  int code = -1;    // exit status; 128 + signal when killed; -1 when it could not start
  std::string out;  // stdout + stderr
};

inline ShellResult shell(const std::string& cmd) {
  ShellResult r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

// Starts args[0] with args (no shell) in the background, stdout to the file stdout_path
// (/dev/null unless given) and stderr to the file stderr_path (both truncated); returns its pid,
// -1 when it could not start. For tests that signal or watch a running command (waitpid it
// afterwards): SIGINT and SIGTERM start at their default actions, also when the tests run
// ignoring them (a non-interactive shell's background job ignores SIGINT).
inline pid_t spawn(const std::vector<std::string>& args, const std::string& stderr_path,
                   const std::string& stdout_path = "/dev/null") {
  std::vector<std::string> a = args;
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t at;
  posix_spawnattr_init(&at);
  sigset_t def;
  sigemptyset(&def);
  sigaddset(&def, SIGINT);
  sigaddset(&def, SIGTERM);
  posix_spawnattr_setsigdefault(&at, &def);
  posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGDEF);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &fa, &at, argv.data(), environ);
  posix_spawnattr_destroy(&at);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

// The first child process of `pid` (e.g. a sweep's worker), waiting up to timeout_s for one;
// 0 when none appeared.
inline pid_t first_child(pid_t pid, double timeout_s) {
  const std::string children =
      "/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children";
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < timeout_s) {
    pid_t child = 0;
    std::ifstream in(children);
    if (in >> child && child > 0) return child;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return 0;
}

// Output only.
inline std::string sh(const std::string& cmd) {
  return shell(cmd).out;
}

// ffprobe: "width,height,r_frame_rate,nb_read_frames" of the first video stream.
inline std::string probe_video(const std::string& path) {
  return sh(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,r_frame_rate,nb_read_frames -of csv=p=0 '" +
      path + "'");
}

}  // namespace bs::test
