// Frame loop: source -> renderer -> PNG / MP4 (see render_job.hpp).
#include "capture/render_job.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "capture/png_io.hpp"
#include "core/error.hpp"

namespace bs::capture {

namespace {
volatile std::sig_atomic_t g_interrupt = 0;
using Handler = void (*)(int);
Handler g_prev_int = SIG_DFL, g_prev_term = SIG_DFL;

extern "C" void on_signal(int sig) {
  g_interrupt = 1;
  std::signal(sig, SIG_DFL);  // a second signal ends the process the usual way
}

double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

InterruptGuard::InterruptGuard() {
  g_interrupt = 0;
  g_prev_int = std::signal(SIGINT, on_signal);
  g_prev_term = std::signal(SIGTERM, on_signal);
}
InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, g_prev_int == SIG_ERR ? SIG_DFL : g_prev_int);
  std::signal(SIGTERM, g_prev_term == SIG_ERR ? SIG_DFL : g_prev_term);
}
bool InterruptGuard::requested() { return g_interrupt != 0; }
void InterruptGuard::reset() { g_interrupt = 0; }

std::string frame_png_name(long k) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frame_%06ld.png", k);
  return buf;
}

RenderResult run_render_job(const RenderJob& job, const FrameSource& source,
                            render::FrameRenderer& renderer, const FrameDone& done) {
  RenderResult res;
  const double t0 = now();
  std::filesystem::create_directories(job.out_dir);
  std::unique_ptr<VideoEncoder> video;
  if (!job.video.empty()) {
    VideoSettings vs = job.video_settings;
    vs.width = job.view.width;
    vs.height = job.view.height;
    vs.fps = job.fps;
    video = std::make_unique<VideoEncoder>(job.out_dir + "/" + job.video, vs);
  }
  render::Image img;
  try {
    for (long i = 0; i < job.frame_count; ++i) {
      if (InterruptGuard::requested()) {
        res.interrupted = true;
        break;
      }
      const long k = job.first_frame + i;
      const double t = static_cast<double>(k) / job.fps;
      const FrameSnapshot snap = source(k, t);
      double a = now();
      renderer.render(snap, job.view, img);
      double b = now();
      res.render_seconds += b - a;
      if (job.png_every > 0 && k % job.png_every == 0) {
        write_png(job.out_dir + "/" + frame_png_name(k), img);
        ++res.pngs;
      }
      a = now();
      res.png_seconds += a - b;
      if (video) video->add(img);
      res.video_seconds += now() - a;
      ++res.frames;
      if (done) done(res.frames, job.frame_count);
    }
  } catch (...) {
    if (video) video->finish();
    throw;
  }
  const double a = now();
  if (video) video->finish();
  res.video_seconds += now() - a;
  res.seconds = now() - t0;
  return res;
}

}  // namespace bs::capture
