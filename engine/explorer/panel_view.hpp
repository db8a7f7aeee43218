// The explorer's ImGui panel, drawn from a Panel declaration and a Session: run controls (play,
// pause, step, reset, time scale), the declared controls by section with their apply rule shown
// next to them, camera presets, live plots (pitch, heave, pendulum rate, PTO power), summary
// numbers, PNG / MP4 buttons. The same layout is drawn in the window (with input) and into
// headless frames (Python `render(panel=True)`, no input). Call inside an ImGui frame.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "session/panel.hpp"
#include "session/session.hpp"

namespace bs::ui {

struct UiState {
  bool playing = true;
  float time_scale = 1.0f;
  bool recording = false;
  std::string status;  // last message: saved file, error of a change
  bool status_error = false;
  std::string camera = "three-quarter";
  bool overlay = false;     // recorded runs: all in one scene, each body in its run's colour
  float history_s = 10.0f;  // plotted time span
  std::vector<std::pair<std::string, std::string>> script_keys;  // (key, help)
  // Full-size windows (a window of at least 1000 x 600): left controls, right plots and summary.
  // Smaller windows are compact: both narrower (at most ~1/3 of the width each), the sections
  // and the plots window start collapsed, so the scene stays visible; the run buttons and
  // Save PNG / MP4 sit at the top of the controls window, always on screen.
  float panel_width = 370;
  float plots_width = 330;
  float plots_height = 356;
  float panel_now = 370;  // the controls window's width in the last layout
  // Screen rectangles of the controls from the last layout (window pixels, top-left origin).
  struct Rect {
    std::string param;
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  std::vector<Rect> layout;
  Rect panel_rect{"window.panel"}, plots_rect{"window.plots"};  // the two windows as drawn
};

struct UiActions {
  bool toggle_play = false, step = false, reset = false;
  bool save_png = false, toggle_video = false;
  bool save_recording = false;  // live scenario: write what is computed as a run folder
  std::string camera;           // a preset chosen
  double seek = -1;             // live scenario: a time chosen on the timeline
};

// Draws the panel window (left edge, full height). Control edits go through Session::set;
// a rejected value is reported in state.status.
UiActions draw_panel(Session& session, const Panel& panel, UiState& state);

// The panel's camera section (live and recorded-run explorers): presets and the mouse help.
void camera_section(const UiState& st, UiActions& act, int flags);

}  // namespace bs::ui
