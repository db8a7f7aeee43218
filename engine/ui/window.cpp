// GLFW explorer window; see window.hpp.
#include "ui/window.hpp"

#include <glad/gl.h>
// glad first; GLFW must not include a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "capture/png_io.hpp"
#include "capture/video_encoder.hpp"
#include "core/error.hpp"
#include "render/camera.hpp"
#include "render/gl_context.hpp"
#include "render/renderer.hpp"
#include "ui/panel_view.hpp"

namespace bs::ui {

namespace {

std::string g_glfw_error;
void on_glfw_error(int code, const char* msg) {
  g_glfw_error = "GLFW error " + std::to_string(code) + ": " + msg;
}

struct Explorer {
  std::shared_ptr<Session> session;
  const Panel* panel = nullptr;
  const ExplorerOptions* opt = nullptr;
  GLFWwindow* win = nullptr;
  UiState st;
  render::CameraSpec cam;
  bool panel_visible = true;
  bool dragging = false, panning = false;
  double last_x = 0, last_y = 0;
  std::vector<std::string> pending_keys;
  bool want_step = false, want_reset = false;
  std::unique_ptr<capture::VideoEncoder> video;
  int png_count = 0;
  size_t changes_printed = 0;

  double radius() const { return session->model().hull.radius; }
  void set_camera(const std::string& preset) {
    cam = render::camera_preset(preset, radius());
    st.camera = preset;
  }
};

std::string key_name(int key) {
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z)
    return std::string(1, static_cast<char>('a' + key - GLFW_KEY_A));
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9)
    return std::string(1, static_cast<char>('0' + key - GLFW_KEY_0));
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return "f" + std::to_string(key - GLFW_KEY_F1 + 1);
  if (key == GLFW_KEY_SPACE) return "space";
  if (key == GLFW_KEY_ESCAPE) return "escape";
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
  int w = 0, h = 0;
  glfwGetWindowSize(e.win, &w, &h);
  return x < e.st.panel_width || (x > w - e.st.plots_width && y < e.st.plots_height);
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

// The scene is drawn into a multisampled framebuffer exactly like render::OffscreenTarget and
// resolved into the window, so window pixels equal headless frames (tests/ui).
class SceneTarget {
 public:
  void resize(int w, int h, int samples) {
    if (w == w_ && h == h_ && samples == req_) return;
    release();
    w_ = w;
    h_ = h;
    req_ = samples;
    GLint max_samples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    const int n = std::clamp(samples, 1, std::max(1, static_cast<int>(max_samples)));
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(2, rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, n > 1 ? n : 0, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, n > 1 ? n : 0, GL_DEPTH24_STENCIL8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb_[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("OpenGL: window scene framebuffer incomplete");
  }
  void bind() {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, w_, h_);
  }
  void resolve_to_window() {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  void release() {
    if (fbo_) {
      glDeleteFramebuffers(1, &fbo_);
      glDeleteRenderbuffers(2, rb_);
    }
    fbo_ = 0;
  }
  ~SceneTarget() { release(); }

 private:
  GLuint fbo_ = 0, rb_[2] = {0, 0};
  int w_ = 0, h_ = 0, req_ = 0;
};

bool same_camera(const render::CameraSpec& a, const render::CameraSpec& b) {
  return a.preset == b.preset && a.target == b.target && a.azimuth_deg == b.azimuth_deg &&
         a.elevation_deg == b.elevation_deg && a.distance == b.distance && a.fov_deg == b.fov_deg &&
         a.follow == b.follow;
}

void handle_key(Explorer& e, const std::string& k) {
  if (k == "space") {
    e.st.playing = !e.st.playing;
  } else if (k == "n") {
    e.want_step = true;
  } else if (k == "r") {
    e.want_reset = true;
  } else if (k == "h") {
    e.panel_visible = !e.panel_visible;
  } else if (k == "escape") {
    glfwSetWindowShouldClose(e.win, 1);
  } else if (k == "1" || k == "2" || k == "3" || k == "4") {
    static const char* presets[] = {"three-quarter", "side", "top", "follow"};
    e.set_camera(presets[k[0] - '1']);
  } else if (k == "f") {
    e.cam.follow = !e.cam.follow;
  } else if (e.opt->on_key) {
    e.opt->on_key(k);
  }
}

}  // namespace

int run_explorer(std::shared_ptr<Session> session, const Panel& panel, const ExplorerOptions& o) {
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
  struct Terminate {
    ~Terminate() { glfwTerminate(); }
  } terminate;
  const ParamSet& p = session->params();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_SAMPLES, 0);  // multisampling happens in SceneTarget
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  Explorer e;
  e.session = session;
  e.panel = &panel;
  e.opt = &o;
  e.win = glfwCreateWindow(o.width, o.height, "buoyscope explorer", nullptr, nullptr);
  if (!e.win)
    throw InputError("cannot create an OpenGL 3.3 core window (" + g_glfw_error +
                     "). Headless alternatives: `buoyscope render`, `buoyscope script`");
  glfwSetWindowPos(e.win, 0, 0);
  glfwMakeContextCurrent(e.win);
  glfwSwapInterval(1);
  const std::string gl = render::load_gl(reinterpret_cast<render::GlGetProc>(glfwGetProcAddress));
  std::cerr << "buoyscope explore: " << gl << "\n";
  glfwSetWindowUserPointer(e.win, &e);
  glfwSetKeyCallback(e.win, key_cb);
  glfwSetMouseButtonCallback(e.win, mouse_button_cb);
  glfwSetCursorPosCallback(e.win, cursor_cb);
  glfwSetScrollCallback(e.win, scroll_cb);

  int rc = 0;
  {
    render::Renderer renderer;
    SceneTarget scene;
    IMGUI_CHECKVERSION();
    ImGuiContext* ctx = ImGui::CreateContext();
    ImGui::SetCurrentContext(ctx);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(e.win, true);  // chains to the callbacks above
    ImGui_ImplOpenGL3_Init("#version 330 core");

    render::RenderOptions ro = render::RenderOptions::from_params(p, e.radius());
    e.cam = ro.camera;
    render::CameraSpec param_cam = ro.camera;
    e.st.camera = ro.camera.preset;
    e.st.playing = !o.start_paused;
    e.st.script_keys = o.key_help;
    auto last = std::chrono::steady_clock::now();
    long frame = 0;
    while (!glfwWindowShouldClose(e.win)) {
      glfwPollEvents();
      auto now = std::chrono::steady_clock::now();
      const double wall = std::min(0.25, std::chrono::duration<double>(now - last).count());
      last = now;
      for (const auto& k : e.pending_keys) handle_key(e, k);
      e.pending_keys.clear();
      try {
        if (e.want_reset) session->reset();
        if (e.want_step) {
          session->step();
          e.st.playing = false;
        }
        if (e.st.playing) session->advance_to(session->time() + wall * e.st.time_scale);
      } catch (const InputError& err) {
        e.st.status = err.what();
        e.st.status_error = true;
        e.st.playing = false;
      }
      e.want_reset = e.want_step = false;
      if (o.on_frame) o.on_frame();

      int fw = 0, fh = 0;
      glfwGetFramebufferSize(e.win, &fw, &fh);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      UiActions act;
      if (e.panel_visible) act = draw_panel(*session, panel, e.st);
      ImGui::Render();

      ro = render::RenderOptions::from_params(session->params(), e.radius());
      // A script (or a panel control) changing render.camera.* moves the window's camera.
      if (!same_camera(ro.camera, param_cam)) {
        param_cam = ro.camera;
        e.cam = ro.camera;
        e.st.camera = ro.camera.preset;
      }
      ro.width = fw;
      ro.height = fh;
      ro.camera = e.cam;
      if (e.panel_visible) ro.hud = false;  // the panel shows the HUD's numbers
      const FrameSnapshot snap = session->snapshot();
      const render::View view = render::make_view(e.cam, snap.position, fw, fh, e.radius());
      scene.resize(fw, fh, ro.msaa);
      scene.bind();
      renderer.draw(snap, view, ro, fw, fh);
      scene.resolve_to_window();
      glViewport(0, 0, fw, fh);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

      if (act.save_png || e.video) {
        render::Image img = read_window(fw, fh);
        if (act.save_png) {
          std::filesystem::create_directories(o.out_dir);
          char name[64];
          std::snprintf(name, sizeof name, "/explore_%03d.png", e.png_count++);
          try {
            capture::write_png(o.out_dir + name, img);
            e.st.status = "saved " + o.out_dir + name;
            e.st.status_error = false;
          } catch (const InputError& err) {
            e.st.status = err.what();
            e.st.status_error = true;
          }
        }
        if (e.video) {
          render::Image even(fw & ~1, fh & ~1);
          for (int y = 0; y < even.height; ++y)
            std::copy_n(img.pixel(0, y), static_cast<size_t>(even.width) * 4, even.pixel(0, y));
          try {
            e.video->add(even);
          } catch (const InputError& err) {
            e.st.status = err.what();
            e.st.status_error = true;
            e.video.reset();
            e.st.recording = false;
          }
        }
      }
      if (act.toggle_video) {
        if (e.video) {
          e.video->finish();
          e.st.status =
              "wrote " + e.video->path() + " (" + std::to_string(e.video->frames()) + " frames)";
          e.st.status_error = false;
          e.video.reset();
          e.st.recording = false;
        } else {
          std::filesystem::create_directories(o.out_dir);
          capture::VideoSettings vs;
          vs.width = fw & ~1;
          vs.height = fh & ~1;
          vs.fps = 30;
          char name[64];
          std::snprintf(name, sizeof name, "/explore_%03d.mp4", e.png_count++);
          try {
            e.video = std::make_unique<capture::VideoEncoder>(o.out_dir + name, vs);
            e.st.recording = true;
            e.st.status = "recording " + o.out_dir + name;
          } catch (const InputError& err) {
            e.st.status = err.what();
            e.st.status_error = true;
          }
        }
      }
      if (act.toggle_play) e.st.playing = !e.st.playing;
      if (act.step) e.want_step = true;
      if (act.reset) e.want_reset = true;
      if (!act.camera.empty()) e.set_camera(act.camera);

      if (o.print_layout) {
        if (frame == 3) {
          for (const auto& r : e.st.layout)
            std::printf("layout %s %.0f %.0f %.0f %.0f\n", r.param.c_str(), r.x0, r.y0, r.x1, r.y1);
          std::printf("ready\n");
        }
        std::printf("frame %ld\n", frame);
        const auto& ch = session->changes();
        for (; e.changes_printed < ch.size(); ++e.changes_printed) {
          const Change& c = ch[e.changes_printed];
          std::printf("change t=%.6f %s=%s (%s)\n", c.t, c.key.c_str(), c.value.c_str(),
                      apply_name(c.apply));
        }
        std::fflush(stdout);
      }
      glfwSwapBuffers(e.win);
      ++frame;
    }
    if (e.video) e.video->finish();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(ctx);
    scene.release();
  }
  glfwDestroyWindow(e.win);
  return rc;
}

}  // namespace bs::ui
