// Headless frames with optional panel; see offscreen.hpp.
#include "explorer/offscreen.hpp"

#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "render/imgui_context.hpp"

namespace bs::ui {

struct OffscreenFrames::Impl {
  render::FrameRenderer frames;  // the pixels of `buoyscope render`, the panel as its overlay
  ImGuiContext* imgui = nullptr;
  ~Impl() {
    if (imgui) {
      frames.make_current();
      render::destroy_imgui_context(imgui);
    }
  }
};

OffscreenFrames::OffscreenFrames() : impl_(std::make_unique<Impl>()) {}
OffscreenFrames::~OffscreenFrames() = default;

std::string OffscreenFrames::description() const {
  return impl_->frames.context_description();
}

render::Image OffscreenFrames::render(const FrameSnapshot& snap, const render::RenderOptions& o,
                                      Session* session, const Panel* panel, UiState* state) {
  Impl& m = *impl_;
  auto draw = [&] {
    ImGuiContext* prev = ImGui::GetCurrentContext();
    if (!m.imgui) m.imgui = render::create_imgui_context();
    ImGui::SetCurrentContext(m.imgui);
    UiState local;
    UiState& st = state ? *state : local;
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(o.width), static_cast<float>(o.height));
    io.DeltaTime = 1.0f / 30.0f;
    for (int pass = 0; pass < 2; ++pass) {
      ImGui_ImplOpenGL3_NewFrame();
      ImGui::NewFrame();
      draw_panel(*session, *panel, st);
      ImGui::Render();
    }
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ImGui::SetCurrentContext(prev);
  };
  render::Image out;
  if (session && panel)
    m.frames.render(snap, o, out, draw);
  else
    m.frames.render(snap, o, out);
  return out;
}

OffscreenFrames& offscreen_frames() {
  // Never destroyed: GL objects must not be released after the context is gone at exit.
  static OffscreenFrames* f = new OffscreenFrames;
  return *f;
}

}  // namespace bs::ui
