// Overlay with the frame's numbers (time, wave, clutch torque, power, energy), drawn with Dear
// ImGui's OpenGL3 backend (built on our glad loader) into the bound framebuffer. Its own ImGui
// context; every frame is laid out twice so the auto-sized panel never depends on earlier frames
// (deterministic frames; ImGui sizes auto-fit windows from the previous frame).
#pragma once

#include <utility>

#include "scene/snapshot.hpp"

struct ImGuiContext;

namespace bs::render {

class Hud {
 public:
  Hud();
  ~Hud();
  Hud(const Hud&) = delete;
  Hud& operator=(const Hud&) = delete;
  // Returns the rows it drew on, counted from the bottom (GL order): [first, end).
  std::pair<int, int> draw(const FrameSnapshot& s, int width, int height);

 private:
  void layout(const FrameSnapshot& s, int width, int height);
  ImGuiContext* ctx_ = nullptr;
  float font_px_ = 0;
};

}  // namespace bs::render
