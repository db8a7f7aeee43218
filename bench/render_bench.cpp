// Renderer and capture benchmark (issue 4): milliseconds per frame at 1280x720 and 1920x1080
// (render + readback), PNG write time, and video export throughput of `render` (render + encode,
// streamed) versus the plain ffmpeg program encoding the same raw frames with the same x264
// preset and CRF, measured in one run. The scene is the default scenario (simulated snapshots).
// usage: bench_render [frames (default 40)] [preset (default veryfast)] [msaa (default: the
// scenario's render.msaa, 1 with the post-process filter)]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "capture/png_io.hpp"
#include "capture/render_job.hpp"
#include "capture/scene_source.hpp"
#include "core/params.hpp"
#include "render/renderer.hpp"

using namespace bs;

namespace {
double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
// Process CPU time (all threads): less sensitive than wall time to other load on the machine.
double cpu() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}
}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 40;
  const std::string preset = argc > 2 ? argv[2] : "veryfast";
  const std::string dir = (std::filesystem::temp_directory_path() / "bench_render").string();
  std::filesystem::create_directories(dir);
  Scenario params =
      Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml");
  auto model = std::make_shared<const Model>(Model::build(params, "default.toml"));
  capture::SimulationSource sim(model);
  std::vector<FrameSnapshot> snaps;
  for (int k = 0; k < n; ++k) snaps.push_back(sim.at(5.0 + k / 30.0));

  render::FrameRenderer fr;
  std::printf("context: %s\n", fr.context_description().c_str());
  render::RenderOptions o = render::RenderOptions::from_params(params, model->hull.radius);
  if (argc > 3) o.msaa = std::atoi(argv[3]);
  render::Image img;
  for (auto [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}}) {
    o.width = w;
    o.height = h;
    fr.render(snaps[0], o, img);  // warm-up (target allocation, shader JIT)
    const double t0 = now(), c0 = cpu();
    for (int k = 0; k < n; ++k) fr.render(snaps[static_cast<size_t>(k)], o, img);
    const double ms = 1000 * (now() - t0) / n, cms = 1000 * (cpu() - c0) / n;
    std::printf("render+readback %dx%d (msaa %d, hud on): %.1f ms/frame wall, %.1f ms CPU\n", w, h,
                o.msaa, ms, cms);
  }
  // Where the time goes: the same frames with the GL waited for after every pass.
  for (auto [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}}) {
    o.width = w;
    o.height = h;
    render::PassTimes pt;
    fr.set_profile(&pt);
    for (int k = 0; k < n; ++k) fr.render(snaps[static_cast<size_t>(k)], o, img);
    fr.set_profile(nullptr);
    const double f = 1000.0 / static_cast<double>(pt.frames);
    const render::PassTime* t[] = {&pt.clear,     &pt.sky,       &pt.bodies, &pt.water_near,
                                   &pt.water_far, &pt.wireframe, &pt.aa,     &pt.hud,
                                   &pt.resolve,   &pt.readback};
    for (const bool wall : {true, false}) {
      double v[10];
      for (int i = 0; i < 10; ++i) v[i] = f * (wall ? t[i]->wall : t[i]->cpu);
      std::printf(
          "profile %dx%d (ms/frame %s): clear %.1f, sky %.1f, hull+pendulum %.1f, water near "
          "%.1f, water far %.1f, wireframe+points %.1f, post-AA %.1f, hud %.1f, resolve %.1f, "
          "readback %.1f\n",
          w, h, wall ? "wall" : "CPU", v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9]);
    }
  }
  // Anti-aliasing: cost and error against a 16-sample reference (2560x1440 with 4x MSAA, 2x2 box
  // downsampled), HUD off, mean absolute difference in 8-bit levels over RGB and the share of
  // pixels off by more than 8 levels; with the wireframe (whose one-pixel lines are half as wide
  // in the reference) and without (polygon edges only).
  for (const bool wire : {true, false}) {
    render::RenderOptions q = o;
    q.hud = false;
    q.wireframe = wire;
    q.width = 2560;
    q.height = 1440;
    q.msaa = 4;
    const render::Image big = fr.render(snaps[0], q);
    q.width = 1280;
    q.height = 720;
    render::Image ref(1280, 720);
    for (int y = 0; y < 720; ++y)
      for (int x = 0; x < 1280; ++x)
        for (int c = 0; c < 4; ++c) {
          int sum = 0;
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) sum += big.pixel(2 * x + dx, 2 * y + dy)[c];
          ref.pixel(x, y)[c] = static_cast<std::uint8_t>((sum + 2) / 4);
        }
    struct Mode {
      const char* name;
      int msaa;
      bool fxaa;
    };
    for (const Mode m : {Mode{"none", 1, false}, Mode{"fxaa", 1, true}, Mode{"msaa 2", 2, false},
                         Mode{"msaa 4", 4, false}}) {
      q.msaa = m.msaa;
      q.fxaa = m.fxaa;
      fr.render(snaps[0], q, img);
      const int reps = 4;
      const double t0 = now(), c0 = cpu();
      for (int k = 0; k < reps; ++k) fr.render(snaps[0], q, img);
      const double ms = 1000 * (now() - t0) / reps, cms = 1000 * (cpu() - c0) / reps;
      double err = 0;
      long off = 0;
      for (size_t i = 0; i < img.rgba.size(); i += 4) {
        int worst = 0;
        for (size_t c = 0; c < 3; ++c) {
          const int d = std::abs(int(img.rgba[i + c]) - int(ref.rgba[i + c]));
          err += d;
          worst = std::max(worst, d);
        }
        off += worst > 8;
      }
      const double px = static_cast<double>(img.rgba.size() / 4);
      std::printf(
          "anti-aliasing 1280x720 %-6s %s: %.1f ms/frame wall, %.1f ms CPU; error vs 16 "
          "samples %.2f levels, %.2f %% of pixels off by > 8\n",
          m.name, wire ? "(wireframe on) " : "(wireframe off)", ms, cms, err / (3 * px),
          100.0 * static_cast<double>(off) / px);
    }
  }
  o.width = 1280;
  o.height = 720;
  fr.render(snaps[0], o, img);
  {
    const int m = 10;
    const double t0 = now(), c0 = cpu();
    for (int k = 0; k < m; ++k) capture::write_png(dir + "/bench.png", img);
    std::printf("PNG write 1280x720: %.1f ms wall, %.1f ms CPU\n", 1000 * (now() - t0) / m,
                1000 * (cpu() - c0) / m);
  }

  // Raw frames for ffmpeg, rendered beforehand (not timed).
  const std::string raw = dir + "/frames.rgba";
  {
    std::FILE* f = std::fopen(raw.c_str(), "wb");
    for (int k = 0; k < n; ++k) {
      fr.render(snaps[static_cast<size_t>(k)], o, img);
      std::fwrite(img.rgba.data(), 1, img.rgba.size(), f);
    }
    std::fclose(f);
  }
  const std::string cmd = "ffmpeg -v error -y -f rawvideo -pix_fmt rgba -s 1280x720 -r 30 -i " +
                          raw + " -c:v libx264 -preset " + preset + " -crf 20 -pix_fmt yuv420p " +
                          dir + "/ffmpeg.mp4";
  auto child_cpu = [] {
    rusage ru{};
    getrusage(RUSAGE_CHILDREN, &ru);
    return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec +
           1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  };
  struct Run {
    double wall = 0, cpu = 0;
    capture::RenderResult res;
  };
  auto run_ffmpeg = [&](Run& r) {
    const double cc0 = child_cpu(), t0 = now();
    if (std::system(cmd.c_str()) != 0) return false;
    r.wall = now() - t0;
    r.cpu = child_cpu() - cc0;
    return true;
  };
  capture::RenderJob job;
  job.out_dir = dir;
  job.video = "buoyscope.mp4";
  job.fps = 30;
  job.frame_count = n;
  job.view = o;
  job.video_settings.preset = preset;
  job.video_settings.crf = 20;
  auto run_ours = [&](Run& r) {
    const double t0 = now(), c1 = cpu();
    r.res = capture::run_render_job(
        job, [&](long k, double) { return snaps[static_cast<size_t>(k)]; }, fr);
    r.wall = now() - t0;
    r.cpu = cpu() - c1;
  };
  Run ff, ours;
  if (!run_ffmpeg(ff)) {
    std::printf("ffmpeg failed: %s\n", cmd.c_str());
    return 1;
  }
  run_ours(ours);
  std::printf("video export 1280x720, %d frames, x264 %s crf 20:\n", n, preset.c_str());
  std::printf("  ffmpeg program on raw frames: %.1f frames/s\n", n / ff.wall);
  std::printf(
      "  buoyscope render+encode:      %.1f frames/s (render %.1f ms, encode %.1f ms "
      "per frame)\n",
      n / ours.wall, 1000 * ours.res.render_seconds / n, 1000 * ours.res.video_seconds / n);
  std::printf(
      "  throughput ratio (buoyscope / ffmpeg): %.2f wall; CPU per frame %.1f ms vs "
      "%.1f ms (ratio %.2f)\n",
      ff.wall / ours.wall, 1000 * ours.cpu / n, 1000 * ff.cpu / n, ff.cpu / ours.cpu);
  std::printf("  post-process on the writer thread: %.1f ms per frame\n",
              1000 * ours.res.compose_seconds / n);
  // The host's speed drifts between the two measurements; two more pairs, alternated, and the
  // median of the three ratios.
  std::vector<double> ratios{ff.wall / ours.wall};
  for (int k = 0; k < 2; ++k) {
    Run f2, o2;
    run_ours(o2);
    if (!run_ffmpeg(f2)) return 1;
    ratios.push_back(f2.wall / o2.wall);
  }
  std::vector<double> sorted = ratios;
  std::sort(sorted.begin(), sorted.end());
  std::printf("  throughput ratio, 3 pairs alternated: %.2f, %.2f, %.2f; median %.2f\n", ratios[0],
              ratios[1], ratios[2], sorted[1]);
  std::filesystem::remove(raw);
  return 0;
}
