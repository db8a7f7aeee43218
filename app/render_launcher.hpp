// The explorer's Save MP4 renders as `buoyscope render RUN_DIR --start A --duration D` child
// processes of the running program (ui::RenderLauncher, given to the window by cmd_explore):
// the video is made by the very command that renders runs headless, so it is identical to that
// command with the same settings, and the window stays interactive meanwhile. The child's
// progress bar (stderr, --progress bar) is read without blocking; the child is stopped
// (SIGTERM: render finalizes the video) when the task is destroyed (the window closes).
#pragma once

#include "session/range_render.hpp"

namespace bs::app {

// The launcher of the running program's `render` (core/process.hpp executable_path()).
ui::RenderLauncher render_launcher();

}  // namespace bs::app
