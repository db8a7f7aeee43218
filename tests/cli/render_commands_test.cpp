// `buoyscope render`, `simulate --record` and `golden` end to end: MP4 checked with ffprobe
// (frame count, size, rate), PNGs byte-identical on a second render, with another output rate
// and when re-rendered from a recording; another solver step changes the pictures only within
// the golden tolerance; SIGINT half way leaves a decodable video holding every frame written as
// PNG; bad input exits 2 with a clear message; golden check fails on a wrong baseline.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "capture/image_compare.hpp"
#include "capture/png_io.hpp"
#include "common/files.hpp"
#include "common/shell.hpp"

namespace fs = std::filesystem;
extern char** environ;

using bs::test::slurp;

namespace {

using Result = bs::test::ShellResult;
using bs::test::sh;
Result run(const std::string& args) {
  return bs::test::shell(std::string(BUOYSCOPE_EXE) + " " + args);
}
std::string probe(const std::string& path) {
  return bs::test::probe_video(path);
}

std::string tmpdir(const std::string& name) {
  return bs::test::fresh_tmpdir("render-" + name);
}

const std::string kDefault = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml";
const std::string kSmall = " --width 160 --height 90 --fps 10 ";

}  // namespace

TEST(RenderCli, VideoAndPngsOfAScenario) {
  const std::string d = tmpdir("basic");
  auto r = run("render " + kDefault + " --out " + d + kSmall + "--duration 1 --png-every 5");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(probe(d + "/video.mp4"), "160,90,10/1,11\n");
  for (const char* f : {"frame_000000.png", "frame_000005.png", "frame_000010.png"}) {
    ASSERT_TRUE(fs::exists(d + "/" + f)) << f;
    const auto img = bs::capture::read_png(d + "/" + f);
    EXPECT_EQ(img.width, 160);
    EXPECT_EQ(img.height, 90);
  }
  EXPECT_FALSE(fs::exists(d + "/frame_000001.png"));
  EXPECT_TRUE(fs::exists(d + "/render.resolved.toml"));
  EXPECT_EQ(sh("ffmpeg -v error -i '" + d + "/video.mp4' -f null -"), "");
}

// Without a video only the frames written as PNGs are drawn, and they are the frames the video
// render writes, byte for byte. (Failed before 2026-12-25: every frame was drawn.)
TEST(RenderCli, PngOnlyRenderDrawsOnlyTheFramesItWrites) {
  const std::string d = tmpdir("pngonly"), v = tmpdir("pngonly-video");
  auto r =
      run("render " + kDefault + " --out " + d + kSmall + "--duration 2 --no-video --png-every 10");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("rendered 3 frames"), std::string::npos) << r.out;
  r = run("render " + kDefault + " --out " + v + kSmall + "--duration 2 --png-every 10");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("rendered 21 frames"), std::string::npos) << r.out;
  for (const char* f : {"frame_000000.png", "frame_000010.png", "frame_000020.png"})
    EXPECT_EQ(slurp(d + "/" + f), slurp(v + "/" + f)) << f;
  EXPECT_FALSE(fs::exists(d + "/frame_000005.png"));
}

// The camera keeps a drifting hull in view: froude-krylov without a database drifts about 4 m in
// 20 s; from the top preset the hull (grey-white) is at the frame's centre at t = 20 s, while a
// fixed target at the start shows only sea there (what every preset did before 2026-12-25).
TEST(RenderCli, CamerasKeepADriftingHullInView) {
  const std::string d = tmpdir("cam-track"), f = tmpdir("cam-fixed");
  const std::string args = "render " + kDefault +
                           " --set hydro.model=froude-krylov --set hydro.database='\"\"' "
                           "--set render.hud=false --camera top --duration 20 --no-video "
                           "--png-every 200 --width 320 --height 180 --fps 10 --out ";
  ASSERT_EQ(run(args + d).code, 0);
  ASSERT_EQ(run(args + f + " --set 'render.camera.target=[0,0,0]'").code, 0);
  auto centre = [](const std::string& png) {
    const auto img = bs::capture::read_png(png);
    double r = 0, g = 0, b = 0;
    int n = 0;
    for (int y = img.height / 2 - 5; y < img.height / 2 + 5; ++y)
      for (int x = img.width / 2 - 5; x < img.width / 2 + 5; ++x, ++n) {
        const auto* p = &img.rgba[4 * (static_cast<size_t>(y) * img.width + x)];
        r += p[0], g += p[1], b += p[2];
      }
    return std::array<double, 3>{r / n, g / n, b / n};
  };
  const auto t = centre(d + "/frame_000200.png"), x = centre(f + "/frame_000200.png");
  EXPECT_GT(t[0], 130) << "hull (grey) at the centre: " << t[0] << " " << t[1] << " " << t[2];
  EXPECT_LT(t[2] - t[0], 40);
  EXPECT_LT(x[0], 90) << "sea (blue) at the centre with a fixed target: " << x[0];
}

TEST(RenderCli, DeterministicAndIndependentOfOutputRateAndRecording) {
  const std::string a = tmpdir("det-a"), b = tmpdir("det-b"), rec = tmpdir("det-rec");
  const std::string common = kSmall + "--start 2 --duration 0.5 --png-every 5 --no-video ";
  ASSERT_EQ(run("render " + kDefault + " --out " + a + common).code, 0);
  ASSERT_EQ(run("render " + kDefault + " --out " + b + common + "--set output.rate_hz=7").code, 0);
  // Recorded at 10 frames/s, re-rendered without simulating.
  auto r =
      run("simulate " + kDefault + " --out " + rec + " --duration 3 --record --set render.fps=10");
  ASSERT_EQ(r.code, 0) << r.out;
  r = run("render " + rec +
          " --width 160 --height 90 --start 2 --duration 0.5 --png-every 5 "
          "--no-video");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"frame_000020.png", "frame_000025.png"}) {
    const std::string pa = slurp(a + "/" + f);
    ASSERT_FALSE(pa.empty()) << f;
    EXPECT_EQ(pa, slurp(b + "/" + f)) << f << " depends on output.rate_hz";
    EXPECT_EQ(pa, slurp(rec + "/" + f)) << f << " differs when re-rendered from the recording";
  }
  // A recording at 10 frames/s renders at 5 (every other frame) but not at 4.
  EXPECT_EQ(run("render " + rec + " --fps 5 --width 160 --height 90 --no-video --duration 1").code,
            0);
  r = run("render " + rec + " --fps 4 --no-video");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("recorded at"), std::string::npos) << r.out;
}

TEST(RenderCli, SolverStepChangesPicturesOnlyWithinTolerance) {
  const std::string a = tmpdir("step-a"), b = tmpdir("step-b");
  // Prescribed hull motion: the remaining difference is the pendulum's integration error.
  const std::string common = kSmall +
                             "--start 3 --duration 0.1 --png-every 1 --no-video "
                             "--set hydro.model='\"prescribed\"' ";
  ASSERT_EQ(run("render " + kDefault + " --out " + a + common).code, 0);
  ASSERT_EQ(
      run("render " + kDefault + " --out " + b + common + "--set solver.steps_per_period=160").code,
      0);
  const auto ia = bs::capture::read_png(a + "/frame_000030.png");
  const auto ib = bs::capture::read_png(b + "/frame_000030.png");
  const auto cmp = bs::capture::compare_images(ib, ia);
  EXPECT_TRUE(cmp.passed) << cmp.summary();
}

TEST(RenderCli, InterruptLeavesDecodableVideoAndPngs) {
  const std::string d = tmpdir("sigint");
  std::vector<std::string> args = {BUOYSCOPE_EXE, "render",     kDefault,   "--out",       d,
                                   "--width",     "160",        "--height", "90",          "--fps",
                                   "10",          "--duration", "30",       "--png-every", "1"};
  const pid_t pid = bs::test::spawn(args, d + "/stderr.txt");
  ASSERT_GT(pid, 0);
  // Wait until a dozen frames exist (well before the 301 frames of the whole render).
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(d + "/frame_000012.png") &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(d + "/frame_000012.png")) << slurp(d + "/stderr.txt");
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130) << slurp(d + "/stderr.txt");
  const std::string err = slurp(d + "/stderr.txt");
  EXPECT_NE(err.find("interrupted"), std::string::npos);
  // The progress says where it stopped, not 100 %.
  EXPECT_NE(err.find("render: stopped at "), std::string::npos) << err;
  EXPECT_EQ(err.find("100%"), std::string::npos) << err;
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(d))
    if (e.path().extension() == ".png") {
      ++pngs;
      EXPECT_NO_THROW(bs::capture::read_png(e.path().string())) << e.path();
    }
  EXPECT_GE(pngs, 13);
  EXPECT_LT(pngs, 301);
  EXPECT_EQ(probe(d + "/video.mp4"), "160,90,10/1," + std::to_string(pngs) + "\n");
  EXPECT_EQ(sh("ffmpeg -v error -i '" + d + "/video.mp4' -f null -"), "");
}

TEST(RenderCli, BadInputExitsTwoWithMessage) {
  const std::string d = tmpdir("bad");
  auto r = run("render " + kDefault + " --out " + d + " --width 161 --height 90 --duration 0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("even"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d + "/video.mp4"));
  // Odd sizes are fine without video.
  r = run("render " + kDefault + " --out " + d +
          " --width 161 --height 91 --fps 10 --duration 0.1 --no-video --png-every 1");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(bs::capture::read_png(d + "/frame_000000.png").width, 161);
  r = run("render " + kDefault + " --out " + d + " --camera fisheye");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("three-quarter"), std::string::npos) << r.out;
  r = run("render " + kDefault + " --set render.video_crf=80");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("render.video_crf"), std::string::npos) << r.out;
  r = run("render " + d);  // a folder without a recorded run
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("scenario.resolved.toml"), std::string::npos) << r.out;
}

// A render split into frame ranges (separate processes) and joined equals the single render
// frame for frame: lossless H.264 (crf 0), so the decoded frames (framemd5: time stamp, size and
// MD5 of every frame) are the rendered pictures themselves.
TEST(RenderCli, FrameRangesJoinedEqualTheSingleRender) {
  const std::string d = tmpdir("join");
  const std::string common = kSmall + "--set render.video_crf=0 --progress none ";
  ASSERT_EQ(run("render " + kDefault + common + "--frames 0:12 --out " + d + "/all").code, 0);
  ASSERT_EQ(run("render " + kDefault + common + "--frames 0:5 --out " + d + "/p0").code, 0);
  auto r = run("render " + kDefault + common + "--frames 5:12 --out " + d + "/p1");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(probe(d + "/p1/video.mp4"), "160,90,10/1,7\n");
  r = run("join " + d + "/joined.mp4 " + d + "/p0/video.mp4 " + d + "/p1/video.mp4");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("12 frames"), std::string::npos) << r.out;
  auto frames = [](const std::string& f) {
    return sh("ffmpeg -v error -i '" + f + "' -f framemd5 - | grep -v '^#'");
  };
  const std::string single = frames(d + "/all/video.mp4");
  EXPECT_EQ(std::count(single.begin(), single.end(), '\n'), 12);
  EXPECT_EQ(frames(d + "/joined.mp4"), single);
  // Parts of renders with other settings, bad ranges: exit 2, nothing written.
  ASSERT_EQ(run("render " + kDefault + kSmall + "--frames 5:12 --out " + d + "/q1").code, 0);
  r = run("join " + d + "/bad.mp4 " + d + "/p0/video.mp4 " + d + "/q1/video.mp4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("q1/video.mp4: the H.264 header"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d + "/bad.mp4"));
  EXPECT_FALSE(fs::exists(d + "/bad.mp4.tmp"));
  r = run("join " + d + "/bad.mp4 " + d + "/p0/render.resolved.toml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("render.resolved.toml"), std::string::npos) << r.out;
  for (const char* bad : {"5:5", "7:3", "x:4", "4"}) {
    r = run("render " + kDefault + kSmall + "--frames " + bad + " --out " + d + "/bad");
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_NE(r.out.find("0 <= A < B"), std::string::npos) << r.out;
  }
  r = run("render " + kDefault + kSmall + "--frames 0:100000 --out " + d + "/bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("after the last frame"), std::string::npos) << r.out;
  r = run("render " + kDefault + kSmall + "--frames 0:4 --start 1 --out " + d + "/bad");
  EXPECT_EQ(r.code, 2);
}

TEST(GoldenCli, CheckFailsOnWrongBaselineAndWritesImages) {
  const std::string d = tmpdir("golden");
  fs::copy_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/tests/golden/top-source-mesh.png",
                d + "/wrong.png");
  std::ofstream(d + "/list.toml") << "baselines = \".\"\n[[case]]\nname = \"wrong\"\n"
                                  << "scenario = \"" << kDefault << "\"\ntimes = [0.0]\n"
                                  << "width = 480\nheight = 270\nset = [\"render.hud=false\"]\n";
  auto r = run("golden check " + d + "/list.toml --out " + d + "/out");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("FAILED  wrong"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(d + "/out/wrong/actual.png"));
  EXPECT_TRUE(fs::exists(d + "/out/wrong/diff.png"));
  // update then check passes.
  ASSERT_EQ(run("golden update " + d + "/list.toml").code, 0);
  r = run("golden check " + d + "/list.toml --out " + d + "/out2");
  EXPECT_EQ(r.code, 0) << r.out;
  std::ofstream(d + "/bad.toml") << "[[case]]\nname = \"x\"\nscenario = \"a.toml\"\ncolour = 1\n";
  r = run("golden check " + d + "/bad.toml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("unknown key 'colour'"), std::string::npos) << r.out;
}

// Long runs say first what they will take: a render of 10001 frames its estimated wall time
// (timed on its first frames), frame count and size, the PNGs it will write with their measured
// size; `simulate --record` (even a short one) the recording's frames x bytes a frame.
TEST(RenderCli, LongRenderAndRecordingPrintTheirEstimateFirst) {
  const std::string d = tmpdir("estimate");
  std::vector<std::string> args = {BUOYSCOPE_EXE, "render",     kDefault,   "--out",       d,
                                   "--width",     "160",        "--height", "90",          "--fps",
                                   "10",          "--duration", "1000",     "--png-every", "50",
                                   "--progress",  "plain"};
  const pid_t pid = bs::test::spawn(args, d + "/stderr.txt");
  ASSERT_GT(pid, 0);
  const auto t0 = std::chrono::steady_clock::now();
  while (slurp(d + "/stderr.txt").find("render: estimated") == std::string::npos &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  const std::string err = slurp(d + "/stderr.txt");
  ASSERT_TRUE(WIFEXITED(st)) << err;
  EXPECT_EQ(WEXITSTATUS(st), 130) << err;
  const std::string first = err.substr(0, err.find('\n'));
  EXPECT_EQ(first.rfind("render: estimated ", 0), 0u) << err;
  EXPECT_NE(first.find(" wall time (from the first "), std::string::npos) << first;
  EXPECT_NE(first.find(" for 10001 frames (160 x 90); video.mp4 "), std::string::npos) << first;
  EXPECT_NE(first.find("; 201 PNGs x "), std::string::npos) << first;

  const Result r =
      run("simulate " + kDefault + " --duration 3 --record --progress none --out " + d + "/rec");
  ASSERT_EQ(r.code, 0) << r.out;
  const size_t at = r.out.find("simulate: estimated ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
  EXPECT_NE(line.find("for 3 s simulated; outputs: timeseries 61 rows x "), std::string::npos)
      << line;
  EXPECT_NE(line.find(", frames.bsrec 91 frames x "), std::string::npos) << line;
}
