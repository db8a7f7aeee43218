// The explorer window's state and its pieces (internal to buoyscope_explorer; see window.hpp): what
// every window has (camera, mouse, keys, the panel's state, captures), and the state of each
// mode - a live scenario (LiveMode, explorer_live.cpp) or recorded runs on a timeline
// (ReplayMode, explorer_replay.cpp). The GLFW/ImGui window itself is explorer_window.cpp, the
// frame loop window.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "capture/video_encoder.hpp"
#include "explorer/panel_view.hpp"
#include "explorer/recorded_run.hpp"
#include "explorer/replay_view.hpp"
#include "explorer/window.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "session/range_render.hpp"
#include "session/session.hpp"
#include "session/timeline.hpp"

struct GLFWwindow;
struct ImGuiContext;

namespace bs::ui {

// A live scenario: the session's worker computes ahead of the display.
struct LiveMode {
  std::shared_ptr<Session> session;
  const Panel* panel = nullptr;
  // Drawing: the scene goes into an MSAA target exactly like a headless frame and is resolved
  // into the window, so window pixels equal `buoyscope render` (tests/explorer).
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<render::OffscreenTarget> scene;
  render::RenderOptions ro;
  render::CameraSpec param_cam;  // the camera the parameters last asked for
  std::unique_ptr<capture::VideoEncoder> video;
  // The MP4 records simulated time at a fixed rate: frame k at t0 + k / fps (the simulation steps
  // exactly 1 / fps per displayed frame while recording and playing).
  double video_t0 = 0;
  long video_k = 0;
  bool video_frame_due = false;
  double video_t = 0;  // time of the frame due
  // The display clock (continuous; the frame shown is the computed one at or before it, so the
  // display waits at the computed edge while playing).
  double live_t = 0, live_shown = 0;
  int live_generation = -1;
  std::string live_error_shown;
  double seek = -1;  // a time chosen on the panel's timeline
  bool want_step = false, want_reset = false;
  int run_count = 0;  // Save recording's folders so far
  size_t changes_printed = 0;

  double video_fps() const { return session->live()->fps(); }
};

// Recorded runs (`explore RUN_DIR ...`): the timeline and one view of the scene per run, left
// to right, each drawn like a headless frame of that run and resolved into its part.
struct ReplayMode {
  std::vector<RecordedRun*> runs;  // the runs drawn (ReplayControl::shown of all_runs)
  std::vector<const RunTrace*> traces;
  std::vector<RecordedRun*> all_runs;
  std::vector<const RunTrace*> all_traces;
  std::shared_ptr<ReplayControl> control;
  std::unique_ptr<Timeline> timeline;
  std::vector<std::unique_ptr<render::Renderer>> renderers;
  std::vector<std::unique_ptr<render::OffscreenTarget>> views;
  std::vector<float> split;  // x of each run's view (window pixels)
  // Save MP4 of a range: one render per run (ExplorerOptions::render_launcher), one after the
  // other.
  RangeExport range;
  std::vector<RangeRender> export_jobs;  // the renders still to start
  std::vector<std::string> export_written;
  size_t export_total = 0;
  bool export_failed = false;
  std::unique_ptr<RenderTask> export_child;
  bool want_export = false;
};

// One explorer window: exactly one of `live` and `replay_mode` is set.
struct Explorer {
  std::unique_ptr<LiveMode> live;
  std::unique_ptr<ReplayMode> replay_mode;
  const ExplorerOptions* opt = nullptr;
  GLFWwindow* win = nullptr;
  UiState st;
  render::CameraSpec cam;
  bool panel_visible = true;
  bool dragging = false, panning = false;
  double last_x = 0, last_y = 0;
  std::vector<std::string> pending_keys;
  std::string status_printed;
  int exit_code = 0;
  int png_count = 0;  // PNG and MP4 files so far (one numbering)
  long frame = 0;

  bool replay() const { return replay_mode != nullptr; }
  double radius() const {
    return live ? live->session->model().hull.radius : replay_mode->runs.front()->hull_radius();
  }
  void set_camera(const std::string& preset) {
    cam = render::camera_preset(preset, radius());
    st.camera = preset;
  }
  void set_status(const std::string& msg, bool error) {
    st.status = msg;
    st.status_error = error;
  }
  void close();  // the window closes after this frame (explorer_window.cpp)
  // The script's per-frame callback (ExplorerOptions::on_frame): a code it returns closes the
  // window with that exit code (window.cpp).
  void script_frame();
  // --print-layout: the status line when it changed (window.cpp).
  void print_status();
};

// explorer_window.cpp: the GLFW window with the explorer's input callbacks (user pointer: the
// Explorer), GL loaded; throws InputError without a display.
GLFWwindow* open_window(const ExplorerOptions& o);
// Dear ImGui on the window (its GLFW and OpenGL 3 backends) for a scope.
class ImGuiScope {
 public:
  explicit ImGuiScope(GLFWwindow* win);
  ~ImGuiScope();
  ImGuiScope(const ImGuiScope&) = delete;
  ImGuiScope& operator=(const ImGuiScope&) = delete;
  void new_frame();           // start an ImGui frame (the panel is built into it)
  void render();              // finish it (ImGui::Render)
  void draw(int fw, int fh);  // draw it over the window's framebuffer

 private:
  ImGuiContext* ctx_ = nullptr;
};
render::Image read_window(int w, int h);  // the back buffer, top-down, opaque

// explorer_live.cpp: a live scenario's frame stages.
bool handle_live_key(Explorer& e, const std::string& k);  // false: a key both modes share
void advance_live(Explorer& e, double wall);
void draw_live(Explorer& e, int fw, int fh);
void add_video_frame(Explorer& e, const render::Image& window);  // when a video frame is due
void toggle_video(Explorer& e, int fw, int fh);  // start or finish the MP4 of the live run
void save_recording(Explorer& e);  // Save recording: the computed run into OUT/run_NNN
void print_live_layout(Explorer& e);

// explorer_replay.cpp: recorded runs' frame stages and the window's runs.
bool handle_replay_key(Explorer& e, const std::string& k);  // false: a key both modes share
void advance_replay(Explorer& e, double wall);
void draw_runs(Explorer& e, int fw, int fh);
void print_replay_layout(Explorer& e);
// The replay state of `runs` for a window with options o (timeline, control, renderers).
std::unique_ptr<ReplayMode> make_replay(std::vector<std::unique_ptr<RecordedRun>>& runs,
                                        const ExplorerOptions& o);
// The window's runs after ReplayControl::open: every list, the timeline (same time, speed and
// state, the end of the longest run) and a renderer per run.
void adopt_runs(ReplayMode& m, std::vector<std::unique_ptr<RecordedRun>>& runs);

}  // namespace bs::ui
