// The explorer's GLFW window and Dear ImGui on it: opening (or the no-display message), the
// mouse and key callbacks (orbit, pan, zoom; keys queued for the frame loop), ImGui's backends,
// the window's pixels read back. See explorer.hpp.
#include <glad/gl.h>

// glad first; GLFW must not include a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "core/error.hpp"
#include "explorer/explorer.hpp"
#include "render/gl_context.hpp"
#include "render/imgui_context.hpp"

namespace bs::ui {

namespace {

std::string g_glfw_error;
void on_glfw_error(int code, const char* msg) {
  g_glfw_error = "GLFW error " + std::to_string(code) + ": " + msg;
}

std::string key_name(int key) {
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z)
    return std::string(1, static_cast<char>('a' + key - GLFW_KEY_A));
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9)
    return std::string(1, static_cast<char>('0' + key - GLFW_KEY_0));
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return "f" + std::to_string(key - GLFW_KEY_F1 + 1);
  if (key == GLFW_KEY_SPACE) return "space";
  if (key == GLFW_KEY_ESCAPE) return "escape";
  if (key == GLFW_KEY_LEFT) return "left";
  if (key == GLFW_KEY_RIGHT) return "right";
  return "";
}

Explorer* self(GLFWwindow* w) {
  return static_cast<Explorer*>(glfwGetWindowUserPointer(w));
}

void key_cb(GLFWwindow* w, int key, int, int action, int mods) {
  if (action != GLFW_PRESS || (mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT))) return;
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantTextInput) return;
  const std::string k = key_name(key);
  if (!k.empty()) self(w)->pending_keys.push_back(k);
}

// Whether window point (x, y) lies on one of the panel's windows. Geometry, not ImGui's
// WantCaptureMouse: that flag is one frame old when a press follows a move at once.
bool over_panel(const Explorer& e, double x, double y) {
  if (!e.panel_visible) return false;
  auto in = [&](const UiState::Rect& r) { return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1; };
  return in(e.st.panel_rect) || in(e.st.plots_rect);
}

void mouse_button_cb(GLFWwindow* w, int button, int action, int) {
  Explorer& e = *self(w);
  glfwGetCursorPos(w, &e.last_x, &e.last_y);
  if (action == GLFW_PRESS && (ImGui::IsAnyItemActive() || over_panel(e, e.last_x, e.last_y)))
    return;
  if (button == GLFW_MOUSE_BUTTON_LEFT) e.dragging = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_RIGHT) e.panning = action == GLFW_PRESS;
}

void orbit_from_current(Explorer& e) {
  if (e.cam.preset != "orbit") {
    e.cam.preset = e.cam.follow ? "follow" : "orbit";
    e.st.camera = "orbit";
  }
}

void cursor_cb(GLFWwindow* w, double x, double y) {
  Explorer& e = *self(w);
  const double dx = x - e.last_x, dy = y - e.last_y;
  e.last_x = x;
  e.last_y = y;
  if (e.dragging) {
    orbit_from_current(e);
    e.cam.azimuth_deg -= 0.3 * dx;
    e.cam.elevation_deg = std::clamp(e.cam.elevation_deg + 0.3 * dy, -85.0, 89.0);
  } else if (e.panning) {
    orbit_from_current(e);
    const double az = e.cam.azimuth_deg * kDegToRad;
    const Vec3 right(-std::sin(az), std::cos(az), 0);
    const double s = 0.0015 * e.cam.distance;
    e.cam.target += -dx * s * right + Vec3(0, 0, dy * s);
    e.cam.follow = false;
  }
}

void scroll_cb(GLFWwindow* w, double, double dy) {
  Explorer& e = *self(w);
  double x = 0, y = 0;
  glfwGetCursorPos(w, &x, &y);
  if (ImGui::IsAnyItemActive() || over_panel(e, x, y)) return;
  orbit_from_current(e);
  e.cam.distance = std::clamp(e.cam.distance * std::pow(0.9, dy), 0.2 * e.radius(), 2000.0);
}

}  // namespace

void Explorer::close() {
  glfwSetWindowShouldClose(win, 1);
}

GLFWwindow* open_window(const ExplorerOptions& o) {
  glfwSetErrorCallback(on_glfw_error);
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
    throw InputError(
        "no display: the explorer needs a window (DISPLAY is not set). Headless alternatives: "
        "`buoyscope render SCENARIO --out DIR` (PNG/MP4), `buoyscope script FILE.py` (panel "
        "API, frames from Python), or run the explorer under `xvfb-run -a buoyscope explore ...`");
  if (!glfwInit())
    throw InputError("cannot open a window (" + g_glfw_error +
                     "). Headless alternatives: `buoyscope render SCENARIO --out DIR`, "
                     "`buoyscope script FILE.py`, or `xvfb-run -a buoyscope explore ...`");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_SAMPLES, 0);  // multisampling happens in the offscreen target
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  GLFWwindow* win = glfwCreateWindow(o.width, o.height, "buoyscope explorer", nullptr, nullptr);
  if (!win) {
    glfwTerminate();
    throw InputError("cannot create an OpenGL 3.3 core window (" + g_glfw_error +
                     "). Headless alternatives: `buoyscope render`, `buoyscope script`");
  }
  glfwSetWindowPos(win, 0, 0);
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  const std::string gl = render::load_gl(reinterpret_cast<render::GlGetProc>(glfwGetProcAddress));
  std::cerr << "buoyscope explore: " << gl << "\n";
  glfwSetKeyCallback(win, key_cb);
  glfwSetMouseButtonCallback(win, mouse_button_cb);
  glfwSetCursorPosCallback(win, cursor_cb);
  glfwSetScrollCallback(win, scroll_cb);
  return win;
}

ImGuiScope::ImGuiScope(GLFWwindow* win) {
  // The GLFW backend chains to the callbacks above.
  ctx_ = render::create_imgui_context([win] { ImGui_ImplGlfw_InitForOpenGL(win, true); });
}

ImGuiScope::~ImGuiScope() {
  render::destroy_imgui_context(ctx_, [] { ImGui_ImplGlfw_Shutdown(); });
}

void ImGuiScope::new_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ImGuiScope::render() {
  ImGui::Render();
}

void ImGuiScope::draw(int fw, int fh) {
  glViewport(0, 0, fw, fh);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

render::Image read_window(int w, int h) {
  render::Image img(w, h);
  std::vector<std::uint8_t> rows(static_cast<size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  for (int y = 0; y < h; ++y)
    std::copy_n(&rows[static_cast<size_t>(h - 1 - y) * w * 4], static_cast<size_t>(w) * 4,
                img.pixel(0, y));
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

}  // namespace bs::ui
