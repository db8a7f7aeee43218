// The frame loop: a source that fails half way (a diverging simulation) still leaves a finished,
// decodable video with every frame rendered before the failure, and the PNGs; the error
// propagates.
#include "capture/render_job.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "common/shell.hpp"
#include "core/error.hpp"

using namespace bs;
namespace fs = std::filesystem;

using bs::test::sh;

TEST(RenderJob, FailingSourceLeavesFinishedVideo) {
  const fs::path d = fs::path(BUOYSCOPE_BINARY_DIR) / "test-tmp" / "render-job-fail";
  fs::remove_all(d);
  capture::RenderJob job;
  job.out_dir = d.string();
  job.video = "v.mp4";
  job.png_every = 4;
  job.fps = 10;
  job.frame_count = 40;
  job.view.width = 128;
  job.view.height = 72;
  job.view.hud = false;
  job.view.camera = render::camera_preset("side", 0.25);
  job.video_settings.preset = "ultrafast";
  render::FrameRenderer fr;
  auto source = [](long k, double t) {
    if (k == 17) throw InputError("simulation diverged at t = " + std::to_string(t));
    FrameSnapshot s;
    s.t = t;
    s.waves.amplitude = 0.03;
    s.waves.k = 3.26;
    s.waves.omega = 5.65;
    s.waves.t = t;
    return s;
  };
  EXPECT_THROW(capture::run_render_job(job, source, fr), InputError);
  EXPECT_EQ(sh("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
               "stream=nb_read_frames -of csv=p=0 '" +
               (d / "v.mp4").string() + "'"),
            "17\n");
  for (int k = 0; k < 17; k += 4) EXPECT_TRUE(fs::exists(d / capture::frame_png_name(k))) << k;
  EXPECT_FALSE(fs::exists(d / capture::frame_png_name(20)));
}
