// HUD overlay with Dear ImGui (see hud.hpp).
#include "render/hud.hpp"

#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/imgui_context.hpp"

namespace bs::render {

Hud::Hud() {
  ImGuiContext* prev = ImGui::GetCurrentContext();
  ctx_ = create_imgui_context();
  ImGui::SetCurrentContext(prev);
}

Hud::~Hud() {
  destroy_imgui_context(ctx_);
}

namespace {
// Values that round to zero at the printed precision print as 0 (no "-0.000").
double shown(double v, double resolution) {
  return std::abs(v) < 0.5 * resolution ? 0.0 : v;
}
}  // namespace

void Hud::layout(const FrameSnapshot& s, int width, int height) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 30.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  const float pad = 0.6f * font_px_;
  ImGui::SetNextWindowPos(ImVec2(pad, pad));
  ImGui::SetNextWindowBgAlpha(0.55f);
  ImGui::Begin("buoyscope", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  ImGui::Text("t        %8.2f s", s.t);
  if (s.wave_frequency_hz > 0 && s.waves.components.size() > 1)  // irregular: Tp, Hs = 2 a_ref
    ImGui::Text("sea      Tp %.2f s  Hs = %.1f mm", 1 / s.wave_frequency_hz,
                2000 * s.wave_amplitude);
  else if (s.wave_frequency_hz > 0)
    ImGui::Text("waves    %8.3f Hz  a = %.1f mm", s.wave_frequency_hz, 1000 * s.wave_amplitude);
  else
    ImGui::Text("waves        none");
  // The pendulum angle wrapped to (-180, 180] deg (it winds up when the pendulum rotates).
  double deg = std::remainder(s.eta7 * 180.0 / 3.14159265358979323846, 360.0);
  if (deg <= -180.0) deg += 360.0;
  ImGui::Text("pendulum %8.1f deg  %.0f deg/s", shown(deg, 0.1),
              shown(s.eta7_dot * 180.0 / 3.14159265358979323846, 1.0));
  ImGui::Text("clutch   %8.3f N m", shown(s.clutch_torque, 1e-3));
  ImGui::Text("PTO      %8.3f W", shown(s.pto_power, 1e-3));
  ImGui::Text("mean     %8.3f W", shown(s.mean_power, 1e-3));
  ImGui::Text("energy   %8.2f J", shown(s.energy_absorbed, 1e-2));
  if (!s.hydro_model.empty()) ImGui::Text("hydro    %s", s.hydro_model.c_str());
  ImGui::End();
}

std::pair<int, int> Hud::draw(const FrameSnapshot& s, int width, int height) {
  ImGuiContext* prev = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(ctx_);
  // Font size follows the image height (13 px at 540 lines, 9 px at 360: the HUD keeps about
  // the same share of any frame); rebuilt when it changes.
  const float px = std::max(8.0f, std::round(13.0f * static_cast<float>(height) / 540.0f));
  if (px != font_px_) {
    font_px_ = px;
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    ImFontConfig cfg;
    cfg.SizePixels = px;
    io.Fonts->AddFontDefault(&cfg);
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
    ImGui::GetStyle() = ImGuiStyle();
    ImGui::StyleColorsDark();
    ImGui::GetStyle().ScaleAllSizes(px / 13.0f);
    ImGui::GetStyle().WindowRounding = 0.4f * px;
  }
  layout(s, width, height);  // warm-up pass: sizes the auto-fit window
  ImGui::EndFrame();
  layout(s, width, height);
  ImGui::Render();
  const ImDrawData* dd = ImGui::GetDrawData();
  float top = static_cast<float>(height), bottom = 0;  // image rows, top-down
  for (int i = 0; i < dd->CmdListsCount; ++i)
    for (const ImDrawVert& v : dd->CmdLists[i]->VtxBuffer) {
      top = std::min(top, v.pos.y);
      bottom = std::max(bottom, v.pos.y);
    }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  ImGui::SetCurrentContext(prev);
  if (bottom < top) return {0, 0};
  // One row of margin each side for the rasterizer's pixel-centre rules.
  const int first = std::max(0, height - static_cast<int>(std::ceil(bottom)) - 1);
  const int end = std::min(height, height - static_cast<int>(std::floor(top)) + 1);
  return {first, end};
}

}  // namespace bs::render
