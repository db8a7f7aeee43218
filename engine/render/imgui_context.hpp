// One Dear ImGui set-up for every overlay drawn with ImGui's OpenGL 3 backend: the render HUD
// (render/hud.hpp), the explorer's panel in offscreen frames (explorer/offscreen.hpp) and in its
// window (explorer/explorer.hpp, with the GLFW backend as well). A context has no imgui.ini or log
// file (runs are reproducible and write nothing beside them), the dark style, and the OpenGL 3
// backend for GLSL "#version 330 core" on the GL context current when it is made.
#pragma once

#include <functional>

struct ImGuiContext;

namespace bs::render {

// A new context, current on return. `platform_init` (may be empty) runs with it current before
// the OpenGL 3 backend starts: a platform backend (the explorer's ImGui_ImplGlfw_InitForOpenGL).
ImGuiContext* create_imgui_context(const std::function<void()>& platform_init = {});

// Shuts down the OpenGL 3 backend of `ctx`, then `platform_shutdown` (may be empty), and
// destroys it, on the GL context it was made for (current when called). The ImGui context current
// before the call is current after it, unless that was `ctx` (then none is).
void destroy_imgui_context(ImGuiContext* ctx, const std::function<void()>& platform_shutdown = {});

}  // namespace bs::render
