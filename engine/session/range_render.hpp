// The renders the explorer's Save MP4 asks for (one per recorded run: its folder, the marked
// time range, its render overrides and the window's camera preset) and the interface of a
// started one. The explorer never starts a process itself: the program that opens the window
// gives it a RenderLauncher (app/render_launcher.cpp runs `buoyscope render` in a child).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace bs::ui {

struct RangeRender {
  std::string run_dir;                   // the recorded run
  std::string out_dir;                   // the render's output folder (video.mp4 inside)
  double start = 0, duration = 0;        // s: frames k / fps in [start, start + duration]
  std::vector<std::string> render_sets;  // the run's render overrides, "key=value"
  std::string camera;                    // a camera preset name, "" for the run's own camera
};

// A render started by a RenderLauncher, polled once per frame of the window; destroying it
// stops a render still running (the video written so far stays playable).
class RenderTask {
 public:
  virtual ~RenderTask() = default;
  virtual bool poll() = 0;                  // reads its progress; true once it has ended
  virtual double progress() const = 0;      // 0 to 1
  virtual int exit_code() const = 0;        // valid once poll() returned true; 0 = written
  virtual std::string message() const = 0;  // its last message or error
};

// Starts one render; throws InputError when it cannot be started.
using RenderLauncher = std::function<std::unique_ptr<RenderTask>(const RangeRender&)>;

}  // namespace bs::ui
