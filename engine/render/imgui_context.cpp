// The one Dear ImGui set-up; see imgui_context.hpp.
#include "render/imgui_context.hpp"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

namespace bs::render {

ImGuiContext* create_imgui_context(const std::function<void()>& platform_init) {
  IMGUI_CHECKVERSION();
  ImGuiContext* ctx = ImGui::CreateContext();
  ImGui::SetCurrentContext(ctx);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  if (platform_init) platform_init();
  ImGui_ImplOpenGL3_Init("#version 330 core");
  return ctx;
}

void destroy_imgui_context(ImGuiContext* ctx, const std::function<void()>& platform_shutdown) {
  if (!ctx) return;
  ImGuiContext* prev = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(ctx);
  ImGui_ImplOpenGL3_Shutdown();
  if (platform_shutdown) platform_shutdown();
  ImGui::DestroyContext(ctx);
  ImGui::SetCurrentContext(prev == ctx ? nullptr : prev);
}

}  // namespace bs::render
