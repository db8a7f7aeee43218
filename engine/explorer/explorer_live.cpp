// The explorer's live scenario: keys, the display clock ahead of which the worker computes,
// the scene drawn like a headless frame, the MP4 in simulated time, Save recording. See
// explorer.hpp.
#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "explorer/explorer.hpp"
#include "explorer/save_run.hpp"

namespace bs::ui {

namespace {

bool same_camera(const render::CameraSpec& a, const render::CameraSpec& b) {
  return a.preset == b.preset && a.target == b.target && a.azimuth_deg == b.azimuth_deg &&
         a.elevation_deg == b.elevation_deg && a.distance == b.distance && a.fov_deg == b.fov_deg &&
         a.follow == b.follow;
}

}  // namespace

bool handle_live_key(Explorer& e, const std::string& k) {
  LiveMode& m = *e.live;
  if (k == "space")
    e.st.playing = !e.st.playing;
  else if (k == "n" || k == "right")
    m.want_step = true;
  else if (k == "left")
    m.seek = std::max(0.0, m.session->time() - 1 / m.video_fps());
  else if (k == "r")
    m.want_reset = true;
  else
    return false;
  return true;
}

namespace {

// The display: the worker computes ahead; the display clock moves by the wall time x the time
// scale while playing and the frame shown is the last computed one at or before it (waiting at
// the computed edge); a video frame is due when its time has been computed.
void advance_clock(Explorer& e, double wall) {
  LiveMode& m = *e.live;
  Session& s = *m.session;
  const double fps = m.video_fps();
  if (s.generation() != m.live_generation || s.time() != m.live_shown) m.live_t = s.time();
  m.live_generation = s.generation();
  if (m.want_reset) {
    s.reset();
    m.live_t = 0;
    // Recording goes on from t = 0: the next video frame is at the new start.
    if (m.video) m.video_t0 = -static_cast<double>(m.video_k) / fps;
  }
  if (m.seek >= 0) {
    m.live_t = m.seek;
    e.st.playing = false;
  }
  if (m.want_step) {
    m.live_t = s.time() + 1 / fps;
    e.st.playing = false;
  }
  const double computed = s.live()->computed();
  m.video_frame_due = false;
  if (e.st.playing && m.video) {
    const double t = m.video_t0 + static_cast<double>(m.video_k) / fps;
    if (t <= computed + 1e-9 / fps) {
      m.live_t = t;
      m.video_frame_due = true;
      m.video_t = t;
    }
  } else if (e.st.playing) {
    m.live_t = std::min(m.live_t + wall * e.st.time_scale, std::max(0.0, computed));
  }
  m.live_shown = s.show(m.live_t);
  if (m.video_frame_due && std::abs(m.live_shown - m.video_t) > 1e-9) m.video_frame_due = false;
  m.seek = -1;
  m.live_generation = s.generation();
  // A diverging run: the worker stops at the last finite state; scrub back, reset or change a
  // parameter to go on.
  const std::string err = s.live()->error();
  if (!err.empty() && err != m.live_error_shown && m.live_t >= computed) {
    e.set_status("model error: " + err, true);
    e.st.playing = false;
  }
  m.live_error_shown = err;
}

}  // namespace

// Stage 1: the simulation advances by the wall time since the last frame times the time scale
// (at most 0.25 s of wall time per frame); while an MP4 is recorded, by exactly one video frame
// (1 / fps of simulated time) instead. Then the script's callback.
void advance_live(Explorer& e, double wall) {
  try {
    advance_clock(e, wall);
  } catch (const InputError& err) {
    e.set_status(err.what(), true);
    e.st.playing = false;
  } catch (const ModelError& err) {
    // A diverging run stops at the last finite state; reset or change a parameter to go on.
    e.set_status(std::string("model error: ") + err.what(), true);
    e.st.playing = false;
  }
  e.live->want_reset = e.live->want_step = false;
  e.script_frame();  // the script may close the window
}

// Stage 2: the scene into the MSAA target, resolved into the window (the panel goes over it).
void draw_live(Explorer& e, int fw, int fh) {
  LiveMode& m = *e.live;
  Session& s = *m.session;
  m.ro = render::RenderOptions::from_params(s.params(), e.radius());
  // A script (or a panel control) changing render.camera.* moves the window's camera.
  if (!same_camera(m.ro.camera, m.param_cam)) {
    m.param_cam = m.ro.camera;
    e.cam = m.ro.camera;
    e.st.camera = m.ro.camera.preset;
  }
  m.ro.width = fw;
  m.ro.height = fh;
  m.ro.camera = e.cam;
  if (e.panel_visible) m.ro.hud = false;  // the panel shows the HUD's numbers
  // Interactive frame rate first: no anti-aliasing (multisampling or the post-process filter)
  // while the camera is dragged (the frames of a recording keep full quality; a still window is
  // the headless frame again).
  if ((e.dragging || e.panning) && !m.video) {
    m.ro.msaa = 1;
    m.ro.fxaa = false;
  }
  // The frame at exactly its time k / render.fps, as `buoyscope render` draws it.
  const FrameSnapshot snap = s.snapshot();
  const render::View view = render::make_view(e.cam, snap.position, fw, fh, e.radius());
  if (!m.scene || m.scene->width() != fw || m.scene->height() != fh ||
      m.scene->requested_samples() != m.ro.msaa)
    m.scene = std::make_unique<render::OffscreenTarget>(fw, fh, m.ro.msaa);
  m.scene->bind();
  m.renderer->draw(snap, view, m.ro, fw, fh);
  m.scene->resolve_to(0);
}

void add_video_frame(Explorer& e, const render::Image& img) {
  LiveMode& m = *e.live;
  ++m.video_k;
  render::Image even(img.width & ~1, img.height & ~1);
  for (int y = 0; y < even.height; ++y)
    std::copy_n(img.pixel(0, y), static_cast<size_t>(even.width) * 4, even.pixel(0, y));
  try {
    m.video->add(even);
  } catch (const InputError& err) {
    e.set_status(err.what(), true);
    m.video.reset();
    e.st.recording = false;
  }
}

void toggle_video(Explorer& e, int fw, int fh) {
  LiveMode& m = *e.live;
  if (m.video) {
    try {
      m.video->finish();
      char span[96];
      std::snprintf(span, sizeof span, " frames, t = %.3f - %.3f s at %g frames/s)", m.video_t0,
                    m.video_t0 + static_cast<double>(m.video->frames() - 1) / m.video_fps(),
                    m.video_fps());
      e.set_status("wrote " + m.video->path() + " (" + std::to_string(m.video->frames()) + span,
                   false);
      if (e.opt->print_layout) std::printf("video %s\n", e.st.status.c_str());
    } catch (const InputError& err) {  // a full disk: the fragments written so far stay playable
      e.set_status(err.what(), true);
    }
    m.video.reset();
    e.st.recording = false;
    return;
  }
  capture::VideoSettings vs;
  vs.width = fw & ~1;
  vs.height = fh & ~1;
  vs.fps = m.video_fps();
  char name[64];
  std::snprintf(name, sizeof name, "/explore_%03d.mp4", e.png_count++);
  try {
    make_dir(e.opt->out_dir);
    m.video = std::make_unique<capture::VideoEncoder>(e.opt->out_dir + name, vs);
    m.video_t0 = m.session->time();
    m.video_k = 0;
    m.video_frame_due = false;
    e.st.recording = true;
    e.st.status = "recording " + e.opt->out_dir + name;
  } catch (const InputError& err) {
    e.set_status(err.what(), true);
  }
}

void save_recording(Explorer& e) {
  char name[64];
  std::snprintf(name, sizeof name, "/run_%03d", e.live->run_count++);
  const std::string dir = e.opt->out_dir + name;
  try {
    e.set_status(save_live_run(*e.live->session, dir), false);
  } catch (const InputError& err) {
    e.set_status(err.what(), true);
  }
}

void print_live_layout(Explorer& e) {
  const Session& s = *e.live->session;
  std::printf("live t=%.6f computed=%.6f %s\n", s.time(), s.live()->computed(),
              e.st.playing ? "playing" : "paused");
  e.print_status();
  const auto& ch = s.changes();
  for (size_t& k = e.live->changes_printed; k < ch.size(); ++k) {
    const Change& c = ch[k];
    std::printf("change t=%.6f %s=%s (%s)\n", c.t, c.key.c_str(), c.value.c_str(),
                apply_name(c.apply));
  }
}

}  // namespace bs::ui
