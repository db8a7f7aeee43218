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
#include "capture/run_record.hpp"
#include "capture/video_encoder.hpp"
#include "core/error.hpp"
#include "core/quote.hpp"
#include "render/camera.hpp"
#include "render/gl_context.hpp"
#include "render/renderer.hpp"
#include "run/run.hpp"
#include "ui/panel_view.hpp"
#include "ui/recorded_run.hpp"
#include "ui/render_child.hpp"
#include "ui/replay_view.hpp"
#include "ui/timeline.hpp"

namespace bs::ui {

namespace {

// The explorer's MP4 of a live scenario: the worker's frames, render.fps of simulated time.

std::string g_glfw_error;
void on_glfw_error(int code, const char* msg) {
  g_glfw_error = "GLFW error " + std::to_string(code) + ": " + msg;
}

struct Explorer {
  std::shared_ptr<Session> session;  // a live scenario, or null for recorded runs
  // Recorded runs (`explore RUN_DIR ...`): the timeline and one view of the scene per run, left
  // to right, each drawn like a headless frame of that run and resolved into its part.
  std::vector<RecordedRun*> runs;  // the runs drawn (ReplayControl::shown of all_runs)
  std::vector<const RunTrace*> traces;
  std::vector<RecordedRun*> all_runs;
  std::vector<const RunTrace*> all_traces;
  std::shared_ptr<ReplayControl> control;
  std::unique_ptr<Timeline> timeline;
  std::vector<std::unique_ptr<render::Renderer>> run_renderers;
  std::vector<std::unique_ptr<render::OffscreenTarget>> run_views;
  std::vector<float> split;  // x of each run's view (window pixels)
  // Save MP4 of a range: one `buoyscope render` child per run, one after the other.
  RangeExport range;
  std::vector<std::vector<std::string>> export_jobs;  // argv of the renders still to start
  std::vector<std::string> export_written;
  size_t export_total = 0;
  bool export_failed = false;
  std::unique_ptr<RenderChild> export_child;
  std::string status_printed;
  const Panel* panel = nullptr;
  const ExplorerOptions* opt = nullptr;
  GLFWwindow* win = nullptr;
  UiState st;
  render::CameraSpec cam;
  bool panel_visible = true;
  bool dragging = false, panning = false;
  double last_x = 0, last_y = 0;
  std::vector<std::string> pending_keys;
  bool want_step = false, want_reset = false, want_export = false;
  std::unique_ptr<capture::VideoEncoder> video;
  // The MP4 records simulated time at a fixed rate: frame k at t0 + k / fps (the simulation steps
  // exactly 1 / fps per displayed frame while recording and playing).
  double video_t0 = 0;
  long video_k = 0;
  bool video_frame_due = false;
  double video_t = 0;  // time of the frame due
  // Live scenario: the display clock (continuous; the frame shown is the computed one at or
  // before it, so the display waits at the computed edge while playing).
  double live_t = 0, live_shown = 0;
  int live_generation = -1;
  std::string live_error_shown;
  double seek = -1;  // a time chosen on the panel's timeline
  int exit_code = 0;
  int png_count = 0;
  int run_count = 0;
  size_t changes_printed = 0;
  long frame = 0;
  // Drawing: the scene goes into an MSAA target exactly like a headless frame and is resolved
  // into the window, so window pixels equal `buoyscope render` (tests/ui).
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<render::OffscreenTarget> scene;
  render::RenderOptions ro;
  render::CameraSpec param_cam;  // the camera the parameters last asked for

  bool replay() const { return !session; }
  double video_fps() const { return session->live()->fps(); }
  double radius() const {
    return session ? session->model().hull.radius : runs.front()->hull_radius();
  }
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

bool same_camera(const render::CameraSpec& a, const render::CameraSpec& b) {
  return a.preset == b.preset && a.target == b.target && a.azimuth_deg == b.azimuth_deg &&
         a.elevation_deg == b.elevation_deg && a.distance == b.distance && a.fov_deg == b.fov_deg &&
         a.follow == b.follow;
}

// Keys of the recorded-run timeline; false for the keys both modes share.
bool handle_replay_key(Explorer& e, const std::string& k) {
  Timeline& tl = *e.timeline;
  if (k == "space")
    tl.toggle();
  else if (k == "right" || k == "n")
    tl.step(1);
  else if (k == "left")
    tl.step(-1);
  else if (k == "r")
    tl.seek(0);
  else if (k == "i")
    e.range.t_in = tl.frame_time();
  else if (k == "o")
    e.range.t_out = tl.frame_time();
  else if (k == "m")
    e.want_export = true;
  else
    return false;
  return true;
}

void set_status(Explorer& e, const std::string& msg, bool error) {
  e.st.status = msg;
  e.st.status_error = error;
}

// Save MP4 of [in, out] for each run: `buoyscope render RUN_DIR --start IN --duration D` into
// OUT/<run>_<in>-<out>s, with the run's render overrides and the window's camera preset.
void start_export(Explorer& e) {
  if (e.export_child || !e.export_jobs.empty()) return;
  const double t_in = std::min(e.range.t_in, e.range.t_out < 0 ? e.timeline->end() : e.range.t_out);
  const double t_out =
      std::max(e.range.t_in, e.range.t_out < 0 ? e.timeline->end() : e.range.t_out);
  char span[64], num[2][32];
  std::snprintf(span, sizeof span, "_%.3f-%.3fs", t_in, t_out);
  std::snprintf(num[0], sizeof num[0], "%.17g", t_in);
  std::snprintf(num[1], sizeof num[1], "%.17g", t_out - t_in + 0.5 / e.runs.front()->fps());
  e.export_written.clear();
  for (RecordedRun* r : e.runs) {
    const std::string out = e.opt->out_dir + "/" + r->trace().name + span;
    std::vector<std::string> argv{
        "/proc/self/exe", "render",     r->dir(), "--out",      out,  "--start",
        num[0],           "--duration", num[1],   "--progress", "bar"};
    for (const auto& a : r->render_sets()) argv.insert(argv.end(), {"--set", a});
    for (const char* p : {"three-quarter", "side", "top", "follow"})
      if (e.st.camera == p) argv.insert(argv.end(), {"--camera", p});
    e.export_jobs.push_back(argv);
    e.export_written.push_back(out + "/video.mp4");
  }
  e.export_total = e.export_jobs.size();
  e.export_failed = false;
  e.range.running = true;
  e.range.progress = 0;
}

// Each frame: the running render's progress; the next one when it is done; the outcome.
void poll_export(Explorer& e) {
  if (e.export_child && e.export_child->poll()) {
    const int rc = e.export_child->exit_code();
    const std::string msg = e.export_child->last_message();
    e.export_child.reset();
    if (rc != 0) {
      e.export_failed = true;
      set_status(e, "Save MP4 failed (render exit " + std::to_string(rc) + "): " + msg, true);
      e.export_jobs.clear();
    }
  }
  if (!e.export_child && !e.export_jobs.empty()) {
    try {
      e.export_child = std::make_unique<RenderChild>(e.export_jobs.front());
      e.export_jobs.erase(e.export_jobs.begin());
    } catch (const InputError& err) {
      e.export_failed = true;
      set_status(e, err.what(), true);
      e.export_jobs.clear();
    }
  }
  if (!e.range.running) return;
  const size_t done = e.export_total - e.export_jobs.size() - (e.export_child ? 1 : 0);
  e.range.progress =
      (static_cast<double>(done) + (e.export_child ? e.export_child->progress() : 0.0)) /
      static_cast<double>(std::max<size_t>(1, e.export_total));
  if (!e.export_child && e.export_jobs.empty()) {
    e.range.running = false;
    if (!e.export_failed) {
      std::string files;
      for (const auto& f : e.export_written) files += (files.empty() ? "" : ", ") + f;
      set_status(e, "wrote " + files, false);
    }
  }
}

void handle_key(Explorer& e, const std::string& k) {
  if (e.replay() && handle_replay_key(e, k)) return;
  if (k == "space") {
    e.st.playing = !e.st.playing;
  } else if (k == "n" || k == "right") {
    e.want_step = true;
  } else if (k == "left") {
    e.seek = std::max(0.0, e.session->time() - 1 / e.video_fps());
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

// The live scenario's display: the worker computes ahead; the display clock moves by the wall
// time x the time scale while playing and the frame shown is the last computed one at or before
// it (waiting at the computed edge); a video frame is due when its time has been computed.
void advance_live(Explorer& e, double wall) {
  Session& s = *e.session;
  const double fps = e.video_fps();
  if (s.generation() != e.live_generation || s.time() != e.live_shown) e.live_t = s.time();
  e.live_generation = s.generation();
  if (e.want_reset) {
    s.reset();
    e.live_t = 0;
    // Recording goes on from t = 0: the next video frame is at the new start.
    if (e.video) e.video_t0 = -static_cast<double>(e.video_k) / fps;
  }
  if (e.seek >= 0) {
    e.live_t = e.seek;
    e.st.playing = false;
  }
  if (e.want_step) {
    e.live_t = s.time() + 1 / fps;
    e.st.playing = false;
  }
  const double computed = s.live()->computed();
  e.video_frame_due = false;
  if (e.st.playing && e.video) {
    const double t = e.video_t0 + static_cast<double>(e.video_k) / fps;
    if (t <= computed + 1e-9 / fps) {
      e.live_t = t;
      e.video_frame_due = true;
      e.video_t = t;
    }
  } else if (e.st.playing) {
    e.live_t = std::min(e.live_t + wall * e.st.time_scale, std::max(0.0, computed));
  }
  e.live_shown = s.show(e.live_t);
  if (e.video_frame_due && std::abs(e.live_shown - e.video_t) > 1e-9) e.video_frame_due = false;
  e.seek = -1;
  e.live_generation = s.generation();
  // A diverging run: the worker stops at the last finite state; scrub back, reset or change a
  // parameter to go on.
  const std::string err = s.live()->error();
  if (!err.empty() && err != e.live_error_shown && e.live_t >= computed) {
    set_status(e, "model error: " + err, true);
    e.st.playing = false;
  }
  e.live_error_shown = err;
}

// Stage 1 of a frame: keys (built-in, then the script's), then the simulation advances by the
// wall time since the last frame times the time scale (at most 0.25 s of wall time per frame);
// while an MP4 is recorded, by exactly one video frame (1 / fps of simulated time) instead.
void advance(Explorer& e, double wall) {
  for (const auto& k : e.pending_keys) handle_key(e, k);
  e.pending_keys.clear();
  if (e.replay()) {  // recorded runs: the timeline moves, nothing is simulated
    e.timeline->advance(wall);
    if (e.opt->on_frame) {
      if (const std::optional<int> code = e.opt->on_frame()) {
        e.exit_code = *code;
        glfwSetWindowShouldClose(e.win, 1);
      }
    }
    // The script's choices (buoyscope.explorer()): layout and the runs drawn.
    e.st.overlay = e.control->overlay;
    e.runs.clear();
    e.traces.clear();
    for (size_t i = 0; i < e.all_runs.size(); ++i)
      if (e.control->shown[i]) {
        e.runs.push_back(e.all_runs[i]);
        e.traces.push_back(e.all_traces[i]);
      }
    if (e.want_export) start_export(e);
    e.want_export = false;
    poll_export(e);
    return;
  }
  try {
    advance_live(e, wall);
  } catch (const InputError& err) {
    set_status(e, err.what(), true);
    e.st.playing = false;
  } catch (const ModelError& err) {
    // A diverging run stops at the last finite state; reset or change a parameter to go on.
    set_status(e, std::string("model error: ") + err.what(), true);
    e.st.playing = false;
  }
  e.want_reset = e.want_step = false;
  if (e.opt->on_frame) {
    if (const std::optional<int> code = e.opt->on_frame()) {  // the script closes the window
      e.exit_code = *code;
      glfwSetWindowShouldClose(e.win, 1);
    }
  }
}

// Stage 2 for recorded runs: run i's frame at the timeline's time into its own MSAA target of
// its part of the window (exactly a headless frame of that size), resolved side by side. Several
// runs share the part right of the controls while the panel shows (the whole window without it);
// one run has the whole window, as a live scenario does.
// Overlay (several runs in one scene): the first run's frame over the whole window, the other
// runs' bodies drawn into it, each hull and pendulum in its run's colour.
void draw_overlay(Explorer& e, int fw, int fh) {
  const size_t n = e.runs.size();
  e.run_views.resize(1);
  e.split.assign(n, e.panel_visible ? e.st.panel_rect.x1 : 0.0f);  // the labels, stacked
  std::vector<const FrameSnapshot*> snaps;
  for (RecordedRun* run : e.runs) {
    const long k = std::lround(std::floor(e.timeline->time() * run->fps() + 1e-9));
    snaps.push_back(&run->frame(k));
  }
  RecordedRun& first = *e.runs.front();
  render::RenderOptions ro =
      render::RenderOptions::from_params(first.params(), first.hull_radius());
  ro.width = fw;
  ro.height = fh;
  ro.camera = e.cam;
  if (e.panel_visible) ro.hud = false;
  auto tint = [&](size_t i) {
    const auto& c = e.traces[i]->colour;
    return Vec3(c[0], c[1], c[2]);
  };
  ro.tint = tint(0);
  for (size_t i = 1; i < n; ++i) ro.bodies.push_back({snaps[i], tint(i)});
  auto& target = e.run_views[0];
  if (!target || target->width() != fw || target->height() != fh ||
      target->requested_samples() != ro.msaa)
    target = std::make_unique<render::OffscreenTarget>(fw, fh, ro.msaa);
  target->bind();
  const render::View view =
      render::make_view(e.cam, snaps[0]->position, fw, fh, first.hull_radius());
  e.run_renderers[0]->draw(*snaps[0], view, ro, fw, fh);
  target->resolve_to(0);
  glViewport(0, 0, fw, fh);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void draw_runs(Explorer& e, int fw, int fh) {
  const size_t n = e.runs.size();
  if (n > 1 && e.st.overlay) return draw_overlay(e, fw, fh);
  e.run_views.resize(n);
  e.split.resize(n);
  const int left = n > 1 && e.panel_visible ? std::clamp(static_cast<int>(e.st.panel_rect.x1), 0,
                                                         fw - static_cast<int>(n))
                                            : 0;
  const long span = fw - left;
  for (size_t i = 0; i < n; ++i) {
    const int x0 = left + static_cast<int>(span * static_cast<long>(i) / static_cast<long>(n));
    const int x1 = left + static_cast<int>(span * static_cast<long>(i + 1) / static_cast<long>(n));
    const int w = std::max(1, x1 - x0);
    e.split[i] = static_cast<float>(x0);
    RecordedRun& run = *e.runs[i];
    const long k = std::lround(std::floor(e.timeline->time() * run.fps() + 1e-9));
    const FrameSnapshot& snap = run.frame(k);
    render::RenderOptions ro = render::RenderOptions::from_params(run.params(), run.hull_radius());
    ro.width = w;
    ro.height = fh;
    ro.camera = e.cam;
    if (e.panel_visible) ro.hud = false;
    if (e.dragging || e.panning) ro.msaa = 1;  // interactive frame rate first (see draw)
    auto& target = e.run_views[i];
    if (!target || target->width() != w || target->height() != fh ||
        target->requested_samples() != ro.msaa)
      target = std::make_unique<render::OffscreenTarget>(w, fh, ro.msaa);
    target->bind();
    const render::View view = render::make_view(e.cam, snap.position, w, fh, run.hull_radius());
    e.run_renderers[i]->draw(snap, view, ro, w, fh);
    target->resolve_to(0, x0, 0);
  }
  if (left > 0) {  // the strip under the controls window
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, left, fh);
    glClearColor(0.08f, 0.09f, 0.11f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  }
  glViewport(0, 0, fw, fh);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

// Stage 2: the scene into the MSAA target, resolved into the window, the panel over it.
void draw(Explorer& e, int fw, int fh) {
  if (e.replay()) return draw_runs(e, fw, fh);
  Session& s = *e.session;
  e.ro = render::RenderOptions::from_params(s.params(), e.radius());
  // A script (or a panel control) changing render.camera.* moves the window's camera.
  if (!same_camera(e.ro.camera, e.param_cam)) {
    e.param_cam = e.ro.camera;
    e.cam = e.ro.camera;
    e.st.camera = e.ro.camera.preset;
  }
  e.ro.width = fw;
  e.ro.height = fh;
  e.ro.camera = e.cam;
  if (e.panel_visible) e.ro.hud = false;  // the panel shows the HUD's numbers
  // Interactive frame rate first: no anti-aliasing (multisampling or the post-process filter)
  // while the camera is dragged (the frames of a recording keep full quality; a still window is
  // the headless frame again).
  if ((e.dragging || e.panning) && !e.video) {
    e.ro.msaa = 1;
    e.ro.fxaa = false;
  }
  // The frame at exactly its time k / render.fps, as `buoyscope render` draws it.
  const FrameSnapshot snap = s.snapshot();
  const render::View view = render::make_view(e.cam, snap.position, fw, fh, e.radius());
  if (!e.scene || e.scene->width() != fw || e.scene->height() != fh ||
      e.scene->requested_samples() != e.ro.msaa)
    e.scene = std::make_unique<render::OffscreenTarget>(fw, fh, e.ro.msaa);
  e.scene->bind();
  e.renderer->draw(snap, view, e.ro, fw, fh);
  e.scene->resolve_to(0);
  glViewport(0, 0, fw, fh);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void save_png(Explorer& e, const render::Image& img) {
  std::filesystem::create_directories(e.opt->out_dir);
  char name[64];
  std::snprintf(name, sizeof name, "/explore_%03d.png", e.png_count++);
  try {
    capture::write_png(e.opt->out_dir + name, img);
    set_status(e, "saved " + e.opt->out_dir + name, false);
  } catch (const InputError& err) {
    set_status(e, err.what(), true);
  }
}

// The live changes since the last reset (the run restarted then) as summary.json's
// "explorer_changes": each applied at its time t, so the saved run is described exactly.
std::string changes_json(const Session& s) {
  const auto& ch = s.changes();
  size_t first = 0;
  for (size_t i = 0; i < ch.size(); ++i)
    if (ch[i].apply == Apply::Reset) first = i + 1;
  std::string j = "\"explorer_changes\": [";
  bool any = false;
  for (size_t i = first; i < ch.size(); ++i) {
    if (ch[i].apply != Apply::Live) continue;
    char t[32];
    std::snprintf(t, sizeof t, "%.17g", ch[i].t);
    // key and value as JSON strings, escaped (a string value arrives in TOML quotes: "linear").
    j += std::string(any ? ", " : "") + "{\"t\": " + t + ", \"key\": " + quote_string(ch[i].key) +
         ", \"value\": " + quote_string(ch[i].value) + "}";
    any = true;
  }
  return j + "]";
}

// Save recording (live scenario): what the worker has computed, written like `simulate --record`
// (time series, summary, resolved scenario, frames.bsrec, run.manifest, each file through
// core/atomic_file) into OUT/run_NNN, so `explore` and `render` open it.
void save_recording(Explorer& e) {
  Session& s = *e.session;
  const LiveRun& live = *s.live();
  char name[64];
  std::snprintf(name, sizeof name, "/run_%03d", e.run_count++);
  const std::string dir = e.opt->out_dir + name;
  try {
    const std::vector<FrameSnapshot> frames = live.all_frames();
    std::vector<Sample> samples = live.all_samples();
    if (frames.empty()) throw InputError(dir + ": nothing computed yet to save");
    while (!samples.empty() && samples.back().t > frames.back().t) samples.pop_back();
    Scenario p = s.params();
    p.set("output.dir", dir, "Save recording");
    run::RunOptions o;
    o.outputs = o.known_outputs = {capture::kRecordFile};
    const bool partial = !live.error().empty() && live.computed() <= frames.back().t;
    o.on_complete = [&] {
      capture::RunRecorder rec(dir, live.fps());
      for (const auto& f : frames) rec.add(f);
      rec.finish(partial);
    };
    run::write_computed_run(p, s.model(), samples, live.load_parts(), dir, "explore",
                            changes_json(s), o);
    char what[128];
    std::snprintf(what, sizeof what, " (t = 0 - %.3f s, %zu frames)", frames.back().t,
                  frames.size());
    set_status(e, "saved the run to " + dir + what, false);
  } catch (const InputError& err) {
    set_status(e, err.what(), true);
  }
}

void toggle_video(Explorer& e, int fw, int fh) {
  if (e.replay()) {  // recorded runs: Save MP4 of the marked range
    e.want_export = true;
    return;
  }
  if (e.video) {
    try {
      e.video->finish();
      char span[96];
      std::snprintf(span, sizeof span, " frames, t = %.3f - %.3f s at %g frames/s)", e.video_t0,
                    e.video_t0 + static_cast<double>(e.video->frames() - 1) / e.video_fps(),
                    e.video_fps());
      set_status(e, "wrote " + e.video->path() + " (" + std::to_string(e.video->frames()) + span,
                 false);
      if (e.opt->print_layout) std::printf("video %s\n", e.st.status.c_str());
    } catch (const InputError& err) {  // a full disk: the fragments written so far stay playable
      set_status(e, err.what(), true);
    }
    e.video.reset();
    e.st.recording = false;
    return;
  }
  std::filesystem::create_directories(e.opt->out_dir);
  capture::VideoSettings vs;
  vs.width = fw & ~1;
  vs.height = fh & ~1;
  vs.fps = e.video_fps();
  char name[64];
  std::snprintf(name, sizeof name, "/explore_%03d.mp4", e.png_count++);
  try {
    e.video = std::make_unique<capture::VideoEncoder>(e.opt->out_dir + name, vs);
    e.video_t0 = e.session->time();
    e.video_k = 0;
    e.video_frame_due = false;
    e.st.recording = true;
    e.st.status = "recording " + e.opt->out_dir + name;
  } catch (const InputError& err) {
    set_status(e, err.what(), true);
  }
}

// Stage 3: PNG of the window and the next video frame, then the panel's other actions.
void capture_and_act(Explorer& e, const UiActions& act, int fw, int fh) {
  const bool video_frame = e.video && e.video_frame_due;
  if (act.save_png || video_frame) {
    const render::Image img = read_window(fw, fh);
    if (act.save_png) save_png(e, img);
    if (video_frame) {
      ++e.video_k;
      render::Image even(fw & ~1, fh & ~1);
      for (int y = 0; y < even.height; ++y)
        std::copy_n(img.pixel(0, y), static_cast<size_t>(even.width) * 4, even.pixel(0, y));
      try {
        e.video->add(even);
      } catch (const InputError& err) {
        set_status(e, err.what(), true);
        e.video.reset();
        e.st.recording = false;
      }
    }
  }
  if (act.toggle_video) toggle_video(e, fw, fh);
  if (act.save_recording && !e.replay()) save_recording(e);
  if (act.toggle_play) e.st.playing = !e.st.playing;
  if (act.step) e.want_step = true;
  if (act.reset) e.want_reset = true;
  if (!act.camera.empty()) e.set_camera(act.camera);
  if (act.seek >= 0) e.seek = act.seek;
}

// --print-layout (tests/ui): the controls' rectangles once, then every frame and change.
void print_layout(Explorer& e) {
  if (e.frame == 3) {
    for (const auto& r : e.st.layout)
      std::printf("layout %s %.0f %.0f %.0f %.0f\n", r.param.c_str(), r.x0, r.y0, r.x1, r.y1);
    for (const auto* r : {&e.st.panel_rect, &e.st.plots_rect})
      std::printf("layout %s %.0f %.0f %.0f %.0f\n", r->param.c_str(), r->x0, r->y0, r->x1, r->y1);
    std::printf("ready\n");
  }
  std::printf("frame %ld\n", e.frame);
  if (e.replay()) {
    std::printf("time t=%.6f frame=%ld %s speed=%.3f\n", e.timeline->time(), e.timeline->frame(),
                e.timeline->playing() ? "playing" : "paused", e.timeline->speed());
    if (e.st.status != e.status_printed) {
      e.status_printed = e.st.status;
      std::printf("status %s\n", e.st.status.c_str());
    }
    std::fflush(stdout);
    return;
  }
  std::printf("live t=%.6f computed=%.6f %s\n", e.session->time(), e.session->live()->computed(),
              e.st.playing ? "playing" : "paused");
  if (e.st.status != e.status_printed) {
    e.status_printed = e.st.status;
    std::printf("status %s\n", e.st.status.c_str());
  }
  const auto& ch = e.session->changes();
  for (; e.changes_printed < ch.size(); ++e.changes_printed) {
    const Change& c = ch[e.changes_printed];
    std::printf("change t=%.6f %s=%s (%s)\n", c.t, c.key.c_str(), c.value.c_str(),
                apply_name(c.apply));
  }
  std::fflush(stdout);
}

GLFWwindow* open_window(const ExplorerOptions& o) {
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

// The frame loop: poll -> advance -> panel -> draw -> capture -> swap.
void frame_loop(Explorer& e) {
  auto last = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(e.win)) {
    glfwPollEvents();
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::min(0.25, std::chrono::duration<double>(now - last).count());
    last = now;
    advance(e, wall);
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(e.win, &fw, &fh);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    UiActions act;
    if (e.panel_visible)
      act = e.replay() ? draw_replay_panel(*e.timeline, e.traces, e.st, e.split, e.range)
                       : draw_panel(*e.session, *e.panel, e.st);
    if (e.replay()) e.control->overlay = e.st.overlay;  // the panel's choice
    ImGui::Render();
    draw(e, fw, fh);
    capture_and_act(e, act, fw, fh);
    if (e.opt->print_layout) print_layout(e);
    glfwSwapBuffers(e.win);
    ++e.frame;
  }
  if (e.video) e.video->finish();
}

}  // namespace

namespace {

// Opens the window, runs the frame loop, closes it; `view` gives the starting camera.
int run_window(Explorer& e, const ExplorerOptions& o, const Scenario& view) {
  glfwSetErrorCallback(on_glfw_error);
  e.opt = &o;
  e.win = open_window(o);
  struct Close {
    GLFWwindow* w;
    ~Close() {
      glfwDestroyWindow(w);
      glfwTerminate();
    }
  } close{e.win};
  glfwSetWindowUserPointer(e.win, &e);
  e.renderer = std::make_unique<render::Renderer>();
  for (size_t i = 0; i < e.runs.size(); ++i)
    e.run_renderers.push_back(std::make_unique<render::Renderer>());
  IMGUI_CHECKVERSION();
  ImGuiContext* ctx = ImGui::CreateContext();
  ImGui::SetCurrentContext(ctx);
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(e.win, true);  // chains to the callbacks above
  ImGui_ImplOpenGL3_Init("#version 330 core");
  e.ro = render::RenderOptions::from_params(view, e.radius());
  e.cam = e.param_cam = e.ro.camera;
  e.st.camera = e.ro.camera.preset;
  e.st.script_keys = o.key_help;
  frame_loop(e);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(ctx);
  e.scene.reset();
  e.run_views.clear();
  e.run_renderers.clear();
  e.renderer.reset();
  return e.exit_code;
}

}  // namespace

int run_explorer(std::shared_ptr<Session> session, const Panel& panel, const ExplorerOptions& o) {
  Explorer e;
  session->run_on_worker(o.ahead_s);
  e.session = session;
  e.panel = &panel;
  e.st.playing = !o.start_paused;
  return run_window(e, o, session->params());
}

namespace {

// The window's runs after ReplayControl::open: every list, the timeline (same time, speed and
// state, the end of the longest run) and a renderer per run.
void adopt_runs(Explorer& e, std::vector<std::unique_ptr<RecordedRun>>& runs) {
  e.all_runs.clear();
  e.all_traces.clear();
  double end = 0;
  for (auto& r : runs) {
    e.all_runs.push_back(r.get());
    e.all_traces.push_back(&r->trace());
    end = std::max(end, r->duration());
  }
  e.runs = e.all_runs;
  e.traces = e.all_traces;
  auto tl = std::make_unique<Timeline>(end, e.timeline->frame_dt());
  tl->seek(e.timeline->time());
  tl->set_speed(e.timeline->speed());
  if (e.timeline->playing()) tl->play();
  e.timeline = std::move(tl);
  e.control->timeline = e.timeline.get();
  while (e.run_renderers.size() < runs.size())
    e.run_renderers.push_back(std::make_unique<render::Renderer>());
}

}  // namespace

void fill_replay_control(ReplayControl& c, const std::vector<std::unique_ptr<RecordedRun>>& runs,
                         bool overlay) {
  if (c.names.size() == runs.size()) return;  // filled before the script ran
  c.names.clear();
  c.dirs.clear();
  for (const auto& r : runs) {
    c.names.push_back(r->trace().name);
    c.dirs.push_back(r->dir());
  }
  c.shown.assign(runs.size(), true);
  c.overlay = overlay && runs.size() > 1;
}

int run_explorer(std::vector<std::unique_ptr<RecordedRun>>& runs, const ExplorerOptions& o) {
  if (runs.empty()) throw std::logic_error("run_explorer: no recorded run");
  Explorer e;
  double end = 0;
  e.control = o.replay_control ? o.replay_control : std::make_shared<ReplayControl>();
  fill_replay_control(*e.control, runs, o.overlay);
  for (auto& r : runs) {
    e.runs.push_back(r.get());
    e.traces.push_back(&r->trace());
    end = std::max(end, r->duration());
  }
  e.timeline = std::make_unique<Timeline>(end, 1.0 / runs.front()->fps());
  e.timeline->seek(o.start_time);
  e.timeline->set_speed(o.speed);
  if (!o.start_paused) e.timeline->play();
  e.all_runs = e.runs;
  e.all_traces = e.traces;
  e.control->timeline = e.timeline.get();
  e.control->open = [&e, &runs, &o](const std::string& dir) {
    if (!o.reopen) throw InputError("explorer.open: not available in this window");
    std::vector<std::string> dirs = e.control->dirs;
    dirs.push_back(dir);
    auto fresh = o.reopen(dirs);  // InputError: nothing changed
    std::vector<bool> shown = e.control->shown;
    shown.push_back(true);
    runs = std::move(fresh);
    e.control->names.clear();
    fill_replay_control(*e.control, runs, e.control->overlay);
    e.control->shown = shown;
    adopt_runs(e, runs);
  };
  struct Detach {  // the script's object outlives the window's timeline and runs
    ReplayControl& c;
    ~Detach() {
      c.timeline = nullptr;
      c.open = nullptr;
    }
  } detach{*e.control};
  return run_window(e, o, runs.front()->params());
}

}  // namespace bs::ui
