// GLFW explorer window: the frame loop and what both modes share (keys, captures, the layout
// printout); see window.hpp. The modes are explorer_live.cpp and explorer_replay.cpp, the
// window and ImGui set-up explorer_window.cpp.
#include "explorer/window.hpp"

// GLFW must not include a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "capture/png_io.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "explorer/explorer.hpp"

namespace bs::ui {

void Explorer::script_frame() {
  if (!opt->on_frame) return;
  if (const std::optional<int> code = opt->on_frame()) {  // the script closes the window
    exit_code = *code;
    close();
  }
}

void Explorer::print_status() {
  if (st.status != status_printed) {
    status_printed = st.status;
    std::printf("status %s\n", st.status.c_str());
  }
}

namespace {

// The keys both modes share, after the mode's own (built-in, then the script's).
void handle_key(Explorer& e, const std::string& k) {
  if (e.replay() ? handle_replay_key(e, k) : handle_live_key(e, k)) return;
  if (k == "h") {
    e.panel_visible = !e.panel_visible;
  } else if (k == "escape") {
    e.close();
  } else if (k == "1" || k == "2" || k == "3" || k == "4") {
    static const char* presets[] = {"three-quarter", "side", "top", "follow"};
    e.set_camera(presets[k[0] - '1']);
  } else if (k == "f") {
    e.cam.follow = !e.cam.follow;
  } else if (e.opt->on_key) {
    e.opt->on_key(k);
  }
}

// Stage 1 of a frame: keys, then the mode moves on (the simulation or the timeline).
void advance(Explorer& e, double wall) {
  for (const auto& k : e.pending_keys) handle_key(e, k);
  e.pending_keys.clear();
  if (e.replay())
    advance_replay(e, wall);
  else
    advance_live(e, wall);
}

void save_png(Explorer& e, const render::Image& img) {
  char name[64];
  std::snprintf(name, sizeof name, "/explore_%03d.png", e.png_count++);
  try {
    make_dir(e.opt->out_dir);
    capture::write_png(e.opt->out_dir + name, img);
    e.set_status("saved " + e.opt->out_dir + name, false);
  } catch (const InputError& err) {
    e.set_status(err.what(), true);
  }
}

// Stage 3: PNG of the window and the next video frame, then the panel's other actions.
void capture_and_act(Explorer& e, const UiActions& act, int fw, int fh) {
  LiveMode* live = e.live.get();
  const bool video_frame = live && live->video && live->video_frame_due;
  if (act.save_png || video_frame) {
    const render::Image img = read_window(fw, fh);
    if (act.save_png) save_png(e, img);
    if (video_frame) add_video_frame(e, img);
  }
  if (act.toggle_video) {
    if (e.replay())
      e.replay_mode->want_export = true;  // recorded runs: Save MP4 of the marked range
    else
      toggle_video(e, fw, fh);
  }
  if (act.save_recording && live) save_recording(e);
  if (act.toggle_play) e.st.playing = !e.st.playing;
  if (live && act.step) live->want_step = true;
  if (live && act.reset) live->want_reset = true;
  if (!act.camera.empty()) e.set_camera(act.camera);
  if (live && act.seek >= 0) live->seek = act.seek;
}

// --print-layout (tests/explorer): the controls' rectangles once, then every frame and change.
void print_layout(Explorer& e) {
  if (e.frame == 3) {
    for (const auto& r : e.st.layout)
      std::printf("layout %s %.0f %.0f %.0f %.0f\n", r.param.c_str(), r.x0, r.y0, r.x1, r.y1);
    for (const auto* r : {&e.st.panel_rect, &e.st.plots_rect})
      std::printf("layout %s %.0f %.0f %.0f %.0f\n", r->param.c_str(), r->x0, r->y0, r->x1, r->y1);
    std::printf("ready\n");
  }
  std::printf("frame %ld\n", e.frame);
  if (e.replay())
    print_replay_layout(e);
  else
    print_live_layout(e);
  std::fflush(stdout);
}

// The frame loop: poll -> advance -> panel -> draw -> capture -> swap.
void frame_loop(Explorer& e, ImGuiScope& gui) {
  auto last = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(e.win)) {
    glfwPollEvents();
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::min(0.25, std::chrono::duration<double>(now - last).count());
    last = now;
    advance(e, wall);
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(e.win, &fw, &fh);
    gui.new_frame();
    UiActions act;
    ReplayMode* r = e.replay_mode.get();
    if (e.panel_visible)
      act = r ? draw_replay_panel(*r->timeline, r->traces, e.st, r->split, r->range)
              : draw_panel(*e.live->session, *e.live->panel, e.st);
    if (r) r->control->overlay = e.st.overlay;  // the panel's choice
    gui.render();
    if (r)
      draw_runs(e, fw, fh);
    else
      draw_live(e, fw, fh);
    gui.draw(fw, fh);  // the panel over the scene
    capture_and_act(e, act, fw, fh);
    if (e.opt->print_layout) print_layout(e);
    glfwSwapBuffers(e.win);
    ++e.frame;
  }
  if (e.live && e.live->video) e.live->video->finish();
}

// Opens the window, runs the frame loop, closes it; `view` gives the starting camera.
int run_window(Explorer& e, const ExplorerOptions& o, const Scenario& view) {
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
  if (e.live) e.live->renderer = std::make_unique<render::Renderer>();
  if (e.replay())
    for (size_t i = 0; i < e.replay_mode->runs.size(); ++i)
      e.replay_mode->renderers.push_back(std::make_unique<render::Renderer>());
  {
    ImGuiScope gui(e.win);
    const render::RenderOptions ro = render::RenderOptions::from_params(view, e.radius());
    e.cam = ro.camera;
    if (e.live) e.live->param_cam = ro.camera;
    e.st.camera = ro.camera.preset;
    e.st.script_keys = o.key_help;
    frame_loop(e, gui);
  }
  // The GL objects go while the window's context lives.
  if (e.live) {
    e.live->scene.reset();
    e.live->renderer.reset();
  }
  if (e.replay()) {
    e.replay_mode->views.clear();
    e.replay_mode->renderers.clear();
  }
  return e.exit_code;
}

}  // namespace

int run_explorer(std::shared_ptr<Session> session, const Panel& panel, const ExplorerOptions& o) {
  Explorer e;
  session->run_on_worker(o.ahead_s);
  e.live = std::make_unique<LiveMode>();
  e.live->session = session;
  e.live->panel = &panel;
  e.st.playing = !o.start_paused;
  return run_window(e, o, session->params());
}

int run_explorer(std::vector<std::unique_ptr<RecordedRun>>& runs, const ExplorerOptions& o) {
  Explorer e;
  e.replay_mode = make_replay(runs, o);
  struct Detach {  // the script's object outlives the window's timeline and runs
    ReplayControl& c;
    ~Detach() {
      c.timeline = nullptr;
      c.open = nullptr;
    }
  } detach{*e.replay_mode->control};
  return run_window(e, o, runs.front()->params());
}

}  // namespace bs::ui
