// What a script can do to the recorded-run explorer (`buoyscope explore RUN_DIR ... --script
// FILE.py`; buoyscope.explorer() in the script): the timeline (time, play/pause, speed), the
// layout (side by side or overlaid in one scene) and which of the opened runs are drawn. The
// window and the script share it on the window's thread; the window applies it every frame.
// GL-free.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "session/timeline.hpp"

namespace bs::ui {

struct ReplayControl {
  Timeline* timeline = nullptr;    // the window's (null before the window opens)
  std::vector<std::string> names;  // the run folders' names, in the order given
  std::vector<std::string> dirs;
  std::vector<bool> shown;  // the runs drawn (side by side or overlaid); at least one
  bool overlay = false;
  // Opens one more run folder (1 to 4 in all) as if it had been given on the command line, drawn
  // at once; InputError (nothing changed) when it cannot be shown with the others. Set by
  // `explore` (before the window opens) and by the window.
  std::function<void(const std::string& dir)> open;

  // Which runs are drawn, by index into names; InputError for an empty list, an index out of
  // range or a repeated one.
  void show(const std::vector<int>& runs) {
    if (runs.empty()) throw InputError("explorer.shown: at least one run must be drawn");
    std::vector<bool> s(names.size(), false);
    for (int i : runs) {
      if (i < 0 || i >= static_cast<int>(names.size()))
        throw InputError("explorer.shown: run " + std::to_string(i) + " out of range (0 to " +
                         std::to_string(names.size() - 1) + ")");
      if (s[static_cast<size_t>(i)])
        throw InputError("explorer.shown: run " + std::to_string(i) + " given twice");
      s[static_cast<size_t>(i)] = true;
    }
    shown = s;
  }
  std::vector<int> shown_runs() const {
    std::vector<int> r;
    for (size_t i = 0; i < shown.size(); ++i)
      if (shown[i]) r.push_back(static_cast<int>(i));
    return r;
  }
  Timeline& tl() const {
    if (!timeline) throw InputError("explorer: the window is not open yet");
    return *timeline;
  }
};

}  // namespace bs::ui
