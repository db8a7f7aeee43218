// Benchmark of the explorer's frame loop while a live weak-scatterer run computes on its worker
// thread (session/live_run.hpp; scripts/bench): per displayed frame the session shows the next
// frame time (play at 1x, 30 frames/s), takes the snapshot and draws scene + panel at 640x360 into
// an offscreen target with readback (explorer/offscreen.hpp: the window's renderer and panel
// layout, OSMesa instead of the GLFW window). Target: < 100 ms per frame (docs/validation.md
// "Renderer speed"). bench_explore [FRAMES]   (default 60)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "explorer/offscreen.hpp"
#include "render/renderer.hpp"
#include "session/panel.hpp"
#include "session/session.hpp"

using namespace bs;

namespace {
double process_cpu() {  // CPU seconds of the process: display, llvmpipe's threads, the worker
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::max(5, std::atoi(argv[1])) : 60;
  using Clock = std::chrono::steady_clock;
  Scenario p =
      Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml");
  p.set("hydro.model", std::string("weak-scatterer"));
  p.set("render.camera.preset", std::string("follow"));
  ui::Session s(p, "default.toml");
  const auto t_start = Clock::now();
  s.run_on_worker(10.0);  // waits for the first frame (the worker builds its Simulation)
  const double first = std::chrono::duration<double>(Clock::now() - t_start).count();
  const ui::Panel panel = ui::Panel::default_panel();
  ui::UiState st;
  ui::OffscreenFrames& off = ui::offscreen_frames();
  std::vector<double> ms;
  double clock = 0, warmup = 0, cpu = 0;
  for (int i = -1; i < n; ++i) {  // frame -1: warm-up (GL objects, the first upload)
    const auto t0 = Clock::now();
    const double c0 = process_cpu();
    clock = std::min(clock + 1.0 / 30, std::max(0.0, s.live()->computed()));
    s.show(clock);
    const FrameSnapshot snap = s.snapshot();
    render::RenderOptions o = render::RenderOptions::from_params(s.params(), s.model().hull.radius);
    o.width = 640;
    o.height = 360;
    o.hud = false;
    off.render(snap, o, &s, &panel, &st);
    const double f = 1000 * std::chrono::duration<double>(Clock::now() - t0).count();
    if (i < 0) {
      warmup = f;
    } else {
      ms.push_back(f);
      cpu += 1000 * (process_cpu() - c0) / n;
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t_start).count() - first;
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  double mean = 0;
  for (double x : ms) mean += x / static_cast<double>(ms.size());
  const double p95 = sorted[static_cast<size_t>(0.95 * static_cast<double>(sorted.size() - 1))];
  std::printf("context: %s\n", off.description().c_str());
  std::printf(
      "explore frame 640x360 (scene + panel, readback) while the weak-scatterer worker computes: "
      "%.1f ms mean, %.1f ms p95, %.1f ms max over %d frames (target < 100 ms; warm-up frame "
      "%.0f ms)\n",
      mean, p95, sorted.back(), n, warmup);
  double load = -1;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1;
    std::fclose(f);
  }
  std::printf(
      "  process CPU (display, llvmpipe threads and the worker): %.1f ms per frame; load "
      "average %.1f\n",
      cpu, load);
  std::printf(
      "  worker: first frame after %.2f s; computed to %.2f s of simulated time in %.2f s wall "
      "while the display showed %.2f s\n",
      first, s.live()->computed(), wall, s.time());
  return 0;
}
