// The explorer's panel for recorded runs (`buoyscope explore RUN_DIR [RUN_DIR ...]`): the
// timeline (play/pause, step back and forward, speed 0.1x-10x, a scrub slider over the whole
// run), the runs' legend (colour, folder, the parameters that differ between them), plots of
// the whole runs overlaid in each run's colour with the time cursor (click or drag in a plot to
// seek), camera presets, Save PNG and Save MP4 of a marked range. With several runs the scene is
// split into one view per run (left to right in the order given), each labelled with its run's name
// in its colour. GL-free data in, ImGui calls out; call inside an ImGui frame.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "explorer/panel_view.hpp"
#include "session/timeline.hpp"

namespace bs::ui {

inline constexpr size_t kMaxRuns = 4;  // runs shown side by side

struct RunTrace {
  std::string name;  // the run folder's name
  std::array<float, 3> colour{1, 1, 1};
  std::vector<std::string> legend;  // "key = value" of the parameters that differ
  bool partial = false;             // the run stopped early
  std::vector<float> t, pitch_deg, heave_cm, rate, power;  // one value per recorded frame
};

// Save MP4 of a time range [t_in, t_out] of the timeline (one `buoyscope render` per run).
struct RangeExport {
  double t_in = 0, t_out = -1;  // t_out < 0: the end of the timeline
  bool running = false;
  double progress = 0;  // 0 to 1 over all the runs' videos
};

// Draws the controls window (left) and the plots window (right) and, when `split` has an entry
// per run, each run's label at the bottom left of its part of the scene (x0 of each view, window
// pixels). Timeline edits act on `tl` directly; Save PNG and camera presets come back as actions.
// "Save MP4" comes back as act.toggle_video (the range is in `range`).
UiActions draw_replay_panel(Timeline& tl, const std::vector<const RunTrace*>& runs, UiState& st,
                            const std::vector<float>& split, RangeExport& range);

}  // namespace bs::ui
