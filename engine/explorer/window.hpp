// The explorer window (`buoyscope explore`): GLFW 3.3, OpenGL 3.3 core, the same Renderer as the
// headless path, a live scenario (the ImGui panel of panel_view) or recorded runs on a timeline
// (replay_view), mouse orbit camera, PNG and MP4 capture. Script hooks come in as plain
// callbacks so this library does not depend on Python.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "session/panel.hpp"
#include "session/range_render.hpp"
#include "session/replay_control.hpp"
#include "session/session.hpp"

namespace bs::ui {

class RecordedRun;

struct ExplorerOptions {
  int width = 1280, height = 720;
  std::string out_dir = "captures/explore";  // PNG and MP4 written here
  bool print_layout = false;  // print control rectangles and changes on stdout (tests)
  bool start_paused = false;
  double start_time = 0;  // recorded runs: the timeline's first time (s)
  double speed = 1;       // recorded runs: playback speed (0.1 - 10)
  bool overlay = false;   // recorded runs: start with the runs overlaid in one scene
  // Recorded runs: shared with a script (buoyscope.explorer()); the window fills it.
  std::shared_ptr<ReplayControl> replay_control;
  // Recorded runs: the runs of these folders, checked and prepared as `explore` does (the
  // window's ReplayControl::open calls it with the folders so far plus the new one).
  std::function<std::vector<std::unique_ptr<RecordedRun>>(const std::vector<std::string>&)> reopen;
  double ahead_s = 10;  // live scenario: how far the worker computes ahead of the display (s)
  // Script per-frame callbacks; a returned code closes the window (the explorer's exit code).
  std::function<std::optional<int>()> on_frame;
  std::function<bool(const std::string& key)> on_key;  // script key bindings
  std::vector<std::pair<std::string, std::string>> key_help;
  // Recorded runs: starts the renders of Save MP4 (none: Save MP4 reports it unavailable).
  RenderLauncher render_launcher;
};

// Runs until the window closes; returns the exit code. Throws InputError when no window can be
// opened (no display), with a message pointing to the headless commands.
int run_explorer(std::shared_ptr<Session> session, const Panel& panel, const ExplorerOptions& o);

class RecordedRun;
// Recorded runs (explorer/recorded_run.hpp) on a timeline, side by side; the window shows each
// run's recorded frames (no simulation) with the recorded-run panel (explorer/replay_view.hpp).
int run_explorer(std::vector<std::unique_ptr<RecordedRun>>& runs, const ExplorerOptions& o);
// The runs' names and folders, all shown, overlaid when `overlay` (before a script runs).
void fill_replay_control(ReplayControl& c, const std::vector<std::unique_ptr<RecordedRun>>& runs,
                         bool overlay);

}  // namespace bs::ui
