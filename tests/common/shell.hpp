// Shell helpers shared by the test layers that run commands: output (stdout + stderr) and exit
// status of a shell command, and ffprobe's summary of a video's first stream.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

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
