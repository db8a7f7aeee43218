// Headless frames for scripts: the same Renderer as `buoyscope render` in an OSMesa context,
// optionally with the explorer panel (panel_view) drawn on top, as in the window. Without the
// panel the pixels equal render::FrameRenderer's (tests/script checks byte equality).
#pragma once

#include <memory>

#include "explorer/panel_view.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "session/panel.hpp"
#include "session/session.hpp"

namespace bs::ui {

class OffscreenFrames {
 public:
  OffscreenFrames();
  ~OffscreenFrames();
  OffscreenFrames(const OffscreenFrames&) = delete;
  OffscreenFrames& operator=(const OffscreenFrames&) = delete;

  // Render `snap`; when `session` and `panel` are given, the panel for that session is drawn
  // over the scene (laid out twice so the frame does not depend on earlier frames).
  render::Image render(const FrameSnapshot& snap, const render::RenderOptions& o,
                       Session* session = nullptr, const Panel* panel = nullptr,
                       UiState* state = nullptr);
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One per process, created on first use (OSMesa context + GL objects).
OffscreenFrames& offscreen_frames();

}  // namespace bs::ui
