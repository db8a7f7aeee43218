// A `buoyscope render` child process started by the explorer (Save MP4 of a recorded run's time
// range): the video is made by the very command that renders runs headless, so it is identical
// to `buoyscope render RUN_DIR --start A --duration D` with the same settings, and the window
// stays interactive meanwhile. Its progress bar (stderr, --progress bar) is read without
// blocking; the child is stopped (SIGTERM: render finalizes the video) if the window closes.
#pragma once

#include <string>
#include <vector>

#include "core/process.hpp"

namespace bs::ui {

class RenderChild {
 public:
  // argv[0] is the program (the running buoyscope: executable_path()). InputError when it
  // cannot be started.
  explicit RenderChild(const std::vector<std::string>& argv);
  ~RenderChild();
  RenderChild(const RenderChild&) = delete;
  RenderChild& operator=(const RenderChild&) = delete;

  // Reads what the child wrote so far; true once it has exited (exit_code() is then valid).
  bool poll();
  double progress() const { return progress_; }  // 0 to 1, from the child's progress bar
  int exit_code() const { return exit_code_; }
  // The child's last line of output that is not its progress bar (its message or error).
  std::string last_message() const;

 private:
  void take();
  Child child_;  // stopped (SIGTERM: render finalizes the video) and reaped when destroyed
  bool done_ = false;
  int exit_code_ = -1;
  double progress_ = 0;
  std::string text_;
};

}  // namespace bs::ui
