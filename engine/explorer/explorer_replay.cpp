// The explorer's recorded runs: timeline keys, the script's choices, Save MP4 of a marked range
// (one `buoyscope render` child per run), the runs drawn side by side or overlaid, the window's
// runs made and re-made when a script opens another. See explorer.hpp.
#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/error.hpp"
#include "explorer/explorer.hpp"

namespace bs::ui {

bool handle_replay_key(Explorer& e, const std::string& k) {
  ReplayMode& m = *e.replay_mode;
  Timeline& tl = *m.timeline;
  if (k == "space")
    tl.toggle();
  else if (k == "right" || k == "n")
    tl.step(1);
  else if (k == "left")
    tl.step(-1);
  else if (k == "r")
    tl.seek(0);
  else if (k == "i")
    m.range.t_in = tl.frame_time();
  else if (k == "o")
    m.range.t_out = tl.frame_time();
  else if (k == "m")
    m.want_export = true;
  else
    return false;
  return true;
}

namespace {

// Save MP4 of [in, out] for each run: a render of RUN_DIR from IN for the range into
// OUT/<run>_<in>-<out>s, with the run's render overrides and the window's camera preset.
void start_export(Explorer& e) {
  ReplayMode& m = *e.replay_mode;
  if (m.export_child || !m.export_jobs.empty()) return;
  if (!e.opt->render_launcher) {
    m.export_failed = true;
    e.set_status("Save MP4: this program gives the window no way to render", true);
    return;
  }
  const double end = m.range.t_out < 0 ? m.timeline->end() : m.range.t_out;
  const double t_in = std::min(m.range.t_in, end), t_out = std::max(m.range.t_in, end);
  char span[64];
  std::snprintf(span, sizeof span, "_%.3f-%.3fs", t_in, t_out);
  const std::vector<std::string>& presets = render::camera_presets();
  const bool preset = e.st.camera != "orbit" &&
                      std::find(presets.begin(), presets.end(), e.st.camera) != presets.end();
  m.export_written.clear();
  for (RecordedRun* r : m.runs) {
    RangeRender job;
    job.run_dir = r->dir();
    job.out_dir = e.opt->out_dir + "/" + r->trace().name + span;
    job.start = t_in;
    job.duration = t_out - t_in + 0.5 / m.runs.front()->fps();
    job.render_sets = r->render_sets();
    if (preset) job.camera = e.st.camera;
    m.export_jobs.push_back(job);
    m.export_written.push_back(job.out_dir + "/video.mp4");
  }
  m.export_total = m.export_jobs.size();
  m.export_failed = false;
  m.range.running = true;
  m.range.progress = 0;
}

// Each frame: the running render's progress; the next one when it is done; the outcome.
void poll_export(Explorer& e) {
  ReplayMode& m = *e.replay_mode;
  if (m.export_child && m.export_child->poll()) {
    const int rc = m.export_child->exit_code();
    const std::string msg = m.export_child->message();
    m.export_child.reset();
    if (rc != 0) {
      m.export_failed = true;
      e.set_status("Save MP4 failed (render exit " + std::to_string(rc) + "): " + msg, true);
      m.export_jobs.clear();
    }
  }
  if (!m.export_child && !m.export_jobs.empty()) {
    try {
      m.export_child = e.opt->render_launcher(m.export_jobs.front());
      m.export_jobs.erase(m.export_jobs.begin());
    } catch (const InputError& err) {
      m.export_failed = true;
      e.set_status(err.what(), true);
      m.export_jobs.clear();
    }
  }
  if (!m.range.running) return;
  const size_t done = m.export_total - m.export_jobs.size() - (m.export_child ? 1 : 0);
  m.range.progress =
      (static_cast<double>(done) + (m.export_child ? m.export_child->progress() : 0.0)) /
      static_cast<double>(std::max<size_t>(1, m.export_total));
  if (!m.export_child && m.export_jobs.empty()) {
    m.range.running = false;
    if (!m.export_failed) {
      std::string files;
      for (const auto& f : m.export_written) files += (files.empty() ? "" : ", ") + f;
      e.set_status("wrote " + files, false);
    }
  }
}

// The frame of `run` at the timeline's time.
const FrameSnapshot& frame_now(const ReplayMode& m, RecordedRun& run) {
  const long k = std::lround(std::floor(m.timeline->time() * run.fps() + 1e-9));
  return run.frame(k);
}

// (Re)makes target for a w x h frame of ro.msaa samples when it does not fit, and binds it.
void bind_view(std::unique_ptr<render::OffscreenTarget>& target, int w, int h,
               const render::RenderOptions& ro) {
  if (!target || target->width() != w || target->height() != h ||
      target->requested_samples() != ro.msaa)
    target = std::make_unique<render::OffscreenTarget>(w, h, ro.msaa);
  target->bind();
}

// Overlay (several runs in one scene): the first run's frame over the whole window, the other
// runs' bodies drawn into it, each hull and pendulum in its run's colour.
void draw_overlay(Explorer& e, int fw, int fh) {
  ReplayMode& m = *e.replay_mode;
  const size_t n = m.runs.size();
  m.views.resize(1);
  m.split.assign(n, e.panel_visible ? e.st.panel_rect.x1 : 0.0f);  // the labels, stacked
  std::vector<const FrameSnapshot*> snaps;
  for (RecordedRun* run : m.runs) snaps.push_back(&frame_now(m, *run));
  RecordedRun& first = *m.runs.front();
  render::RenderOptions ro =
      render::RenderOptions::from_params(first.params(), first.hull_radius());
  ro.width = fw;
  ro.height = fh;
  ro.camera = e.cam;
  if (e.panel_visible) ro.hud = false;
  auto tint = [&](size_t i) {
    const auto& c = m.traces[i]->colour;
    return Vec3(c[0], c[1], c[2]);
  };
  ro.tint = tint(0);
  for (size_t i = 1; i < n; ++i) ro.bodies.push_back({snaps[i], tint(i)});
  bind_view(m.views[0], fw, fh, ro);
  const render::View view =
      render::make_view(e.cam, snaps[0]->position, fw, fh, first.hull_radius());
  m.renderers[0]->draw(*snaps[0], view, ro, fw, fh);
  m.views[0]->resolve_to(0);
}

}  // namespace

// Stage 1 for recorded runs: the timeline moves, nothing is simulated; then the script's
// callback and its choices (buoyscope.explorer(): layout and the runs drawn), Save MP4.
void advance_replay(Explorer& e, double wall) {
  ReplayMode& m = *e.replay_mode;
  m.timeline->advance(wall);
  e.script_frame();
  e.st.overlay = m.control->overlay;
  m.runs.clear();
  m.traces.clear();
  for (size_t i = 0; i < m.all_runs.size(); ++i)
    if (m.control->shown[i]) {
      m.runs.push_back(m.all_runs[i]);
      m.traces.push_back(m.all_traces[i]);
    }
  if (m.want_export) start_export(e);
  m.want_export = false;
  poll_export(e);
}

// Stage 2 for recorded runs: run i's frame at the timeline's time into its own MSAA target of
// its part of the window (exactly a headless frame of that size), resolved side by side. Several
// runs share the part right of the controls while the panel shows (the whole window without it);
// one run has the whole window, as a live scenario does.
void draw_runs(Explorer& e, int fw, int fh) {
  ReplayMode& m = *e.replay_mode;
  const size_t n = m.runs.size();
  if (n > 1 && e.st.overlay) return draw_overlay(e, fw, fh);
  m.views.resize(n);
  m.split.resize(n);
  const int left = n > 1 && e.panel_visible ? std::clamp(static_cast<int>(e.st.panel_rect.x1), 0,
                                                         fw - static_cast<int>(n))
                                            : 0;
  const long span = fw - left;
  for (size_t i = 0; i < n; ++i) {
    const int x0 = left + static_cast<int>(span * static_cast<long>(i) / static_cast<long>(n));
    const int x1 = left + static_cast<int>(span * static_cast<long>(i + 1) / static_cast<long>(n));
    const int w = std::max(1, x1 - x0);
    m.split[i] = static_cast<float>(x0);
    RecordedRun& run = *m.runs[i];
    const FrameSnapshot& snap = frame_now(m, run);
    render::RenderOptions ro = render::RenderOptions::from_params(run.params(), run.hull_radius());
    ro.width = w;
    ro.height = fh;
    ro.camera = e.cam;
    if (e.panel_visible) ro.hud = false;
    if (e.dragging || e.panning) ro.msaa = 1;  // interactive frame rate first (see draw_live)
    bind_view(m.views[i], w, fh, ro);
    const render::View view = render::make_view(e.cam, snap.position, w, fh, run.hull_radius());
    m.renderers[i]->draw(snap, view, ro, w, fh);
    m.views[i]->resolve_to(0, x0, 0);
  }
  if (left > 0) {  // the strip under the controls window
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, left, fh);
    glClearColor(0.08f, 0.09f, 0.11f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  }
}

void print_replay_layout(Explorer& e) {
  const Timeline& tl = *e.replay_mode->timeline;
  std::printf("time t=%.6f frame=%ld %s speed=%.3f\n", tl.time(), tl.frame(),
              tl.playing() ? "playing" : "paused", tl.speed());
  e.print_status();
}

void adopt_runs(ReplayMode& m, std::vector<std::unique_ptr<RecordedRun>>& runs) {
  m.all_runs.clear();
  m.all_traces.clear();
  double end = 0;
  for (auto& r : runs) {
    m.all_runs.push_back(r.get());
    m.all_traces.push_back(&r->trace());
    end = std::max(end, r->duration());
  }
  m.runs = m.all_runs;
  m.traces = m.all_traces;
  auto tl = std::make_unique<Timeline>(end, m.timeline->frame_dt());
  tl->seek(m.timeline->time());
  tl->set_speed(m.timeline->speed());
  if (m.timeline->playing()) tl->play();
  m.timeline = std::move(tl);
  m.control->timeline = m.timeline.get();
  while (m.renderers.size() < runs.size())
    m.renderers.push_back(std::make_unique<render::Renderer>());
}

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

std::unique_ptr<ReplayMode> make_replay(std::vector<std::unique_ptr<RecordedRun>>& runs,
                                        const ExplorerOptions& o) {
  if (runs.empty()) throw std::logic_error("run_explorer: no recorded run");
  auto m = std::make_unique<ReplayMode>();
  double end = 0;
  m->control = o.replay_control ? o.replay_control : std::make_shared<ReplayControl>();
  fill_replay_control(*m->control, runs, o.overlay);
  for (auto& r : runs) {
    m->runs.push_back(r.get());
    m->traces.push_back(&r->trace());
    end = std::max(end, r->duration());
  }
  m->timeline = std::make_unique<Timeline>(end, 1.0 / runs.front()->fps());
  m->timeline->seek(o.start_time);
  m->timeline->set_speed(o.speed);
  if (!o.start_paused) m->timeline->play();
  m->all_runs = m->runs;
  m->all_traces = m->traces;
  m->control->timeline = m->timeline.get();
  ReplayMode& mode = *m;
  m->control->open = [&mode, &runs, &o](const std::string& dir) {
    if (!o.reopen) throw InputError("explorer.open: not available in this window");
    std::vector<std::string> dirs = mode.control->dirs;
    dirs.push_back(dir);
    auto fresh = o.reopen(dirs);  // InputError: nothing changed
    std::vector<bool> shown = mode.control->shown;
    shown.push_back(true);
    runs = std::move(fresh);
    mode.control->names.clear();
    fill_replay_control(*mode.control, runs, mode.control->overlay);
    mode.control->shown = shown;
    adopt_runs(mode, runs);
  };
  return m;
}

}  // namespace bs::ui
