// Capture tests: PNG round trips and stable bytes, the image comparison in both directions
// (identical / one-level noise pass; a moved object, a changed block, another size fail; failure
// images written), MP4 checked with ffprobe (frame count, size, frame rate; odd sizes rejected;
// a writer killed without finishing still leaves a decodable file), recorded runs round-trip
// and survive truncation, and recording does not change the simulation.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "capture/image_compare.hpp"
#include "capture/png_io.hpp"
#include "capture/run_record.hpp"
#include "capture/video_encoder.hpp"
#include "common/errors.hpp"
#include "common/files.hpp"
#include "common/shell.hpp"
#include "core/error.hpp"
#include "geometry/hull_surface.hpp"

using namespace bs;
using render::Image;
namespace fs = std::filesystem;

namespace {

std::string tmpdir(const std::string& name) {
  return bs::test::fresh_tmpdir("capture-" + name);
}

using bs::test::sh;
std::string probe(const std::string& path) {
  return bs::test::probe_video(path);
}

// A test pattern: gradients plus a moving square (frame index f).
Image pattern(int w, int h, int f = 0) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(255 * x / w);
      p[1] = static_cast<std::uint8_t>(255 * y / h);
      p[2] = 128;
      p[3] = 255;
      if (x >= 10 + f && x < 30 + f && y >= 10 && y < 30) p[0] = p[1] = p[2] = 250;
    }
  return img;
}

}  // namespace

TEST(Png, RoundTripAndStableBytes) {
  const std::string d = tmpdir("png");
  Image img = pattern(97, 61);
  std::mt19937 rng(3);
  for (auto& v : img.rgba) v = static_cast<std::uint8_t>(v ^ (rng() & 7));
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  capture::write_png(d + "/a.png", img);
  capture::write_png(d + "/b.png", img);
  const Image back = capture::read_png(d + "/a.png");
  EXPECT_EQ(back.width, 97);
  EXPECT_EQ(back.height, 61);
  EXPECT_EQ(back.rgba, img.rgba);
  std::ifstream a(d + "/a.png", std::ios::binary), b(d + "/b.png", std::ios::binary);
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());
  EXPECT_FALSE(fs::exists(d + "/a.png.tmp"));
  EXPECT_THROW(capture::read_png(d + "/missing.png"), InputError);
  std::ofstream(d + "/junk.png") << "not a png";
  EXPECT_THROW(capture::read_png(d + "/junk.png"), InputError);
}

TEST(Compare, IdenticalAndNoisePass) {
  const Image a = pattern(200, 120);
  auto r = capture::compare_images(a, a);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.rms, 0.0);
  Image noisy = a;
  std::mt19937 rng(1);
  for (size_t i = 0; i < noisy.rgba.size(); ++i)
    if (i % 4 != 3)
      noisy.rgba[i] = static_cast<std::uint8_t>(
          std::clamp<int>(noisy.rgba[i] + static_cast<int>(rng() % 3) - 1, 0, 255));
  r = capture::compare_images(noisy, a);
  EXPECT_TRUE(r.passed) << r.summary();
  EXPECT_LT(r.rms, 1.0);
  EXPECT_LE(r.max_diff, 1);
}

TEST(Compare, PerturbedImagesFail) {
  const Image a = pattern(200, 120);
  // The square moved by 3 pixels.
  auto r = capture::compare_images(pattern(200, 120, 3), a);
  EXPECT_FALSE(r.passed) << r.summary();
  // A 12 x 12 block recoloured.
  Image b = a;
  for (int y = 50; y < 62; ++y)
    for (int x = 100; x < 112; ++x)
      b.pixel(x, y)[1] = static_cast<std::uint8_t>(b.pixel(x, y)[1] ^ 0x80);
  r = capture::compare_images(b, a);
  EXPECT_FALSE(r.passed) << r.summary();
  EXPECT_EQ(r.bad_pixels, 144);
  // Global brightness change of 6 levels: no single bad pixel but rms 6 > 2.
  Image c = a;
  for (size_t i = 0; i < c.rgba.size(); ++i)
    if (i % 4 != 3) c.rgba[i] = static_cast<std::uint8_t>(std::min(255, c.rgba[i] + 6));
  r = capture::compare_images(c, a);
  EXPECT_FALSE(r.passed) << r.summary();
  EXPECT_EQ(r.bad_pixels, 0);
  // Another size.
  EXPECT_FALSE(capture::compare_images(pattern(201, 120), a).passed);
}

TEST(Compare, FailureWritesActualAndDiff) {
  const std::string d = tmpdir("compare");
  capture::write_png(d + "/base.png", pattern(64, 48));
  auto r = capture::compare_and_report(pattern(64, 48), d + "/base.png", d + "/out-ok");
  EXPECT_TRUE(r.passed);
  EXPECT_FALSE(fs::exists(d + "/out-ok"));
  r = capture::compare_and_report(pattern(64, 48, 5), d + "/base.png", d + "/out-bad");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(fs::exists(d + "/out-bad/actual.png"));
  EXPECT_TRUE(fs::exists(d + "/out-bad/diff.png"));
  const Image diff = capture::read_png(d + "/out-bad/diff.png");
  EXPECT_EQ(diff.pixel(12, 20)[1], 0);  // magenta where the square moved
  EXPECT_EQ(diff.pixel(50, 40)[0], 0);  // black where nothing changed
}

TEST(Compare, PerturbedGoldenBaselineFails) {
  // The comparer against a real baseline of tests/golden: a small object-sized change fails.
  const std::string base = std::string(BUOYSCOPE_SOURCE_DIR) + "/tests/golden/default-t0.png";
  ASSERT_TRUE(fs::exists(base));
  const Image img = capture::read_png(base);
  EXPECT_TRUE(capture::compare_images(img, img).passed);
  Image p = img;
  for (int y = img.height / 2; y < img.height / 2 + 16; ++y)
    for (int x = img.width / 2; x < img.width / 2 + 16; ++x) {
      auto* q = p.pixel(x, y);
      q[0] = 255, q[1] = 0, q[2] = 0;
    }
  EXPECT_FALSE(capture::compare_images(p, img).passed);
}

TEST(Video, FrameCountSizeAndRate) {
  const std::string d = tmpdir("video");
  capture::VideoSettings vs;
  vs.width = 96;
  vs.height = 64;
  vs.fps = 15;
  vs.preset = "ultrafast";
  {
    capture::VideoEncoder enc(d + "/a.mp4", vs);
    for (int f = 0; f < 45; ++f) enc.add(pattern(96, 64, f));
    enc.finish();
    EXPECT_EQ(enc.frames(), 45);
  }
  EXPECT_EQ(probe(d + "/a.mp4"), "96,64,15/1,45\n");
  // Fractional rate.
  vs.fps = 12.5;
  {
    capture::VideoEncoder enc(d + "/b.mp4", vs);
    for (int f = 0; f < 10; ++f) enc.add(pattern(96, 64, f));
  }  // destructor finishes
  EXPECT_EQ(probe(d + "/b.mp4"), "96,64,25/2,10\n");
}

TEST(Video, OddSizeRejectedWithMessage) {
  const std::string d = tmpdir("video-odd");
  capture::VideoSettings vs;
  vs.width = 97;
  vs.height = 64;
  try {
    capture::VideoEncoder enc(d + "/odd.mp4", vs);
    FAIL() << "odd width accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("even"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("97 x 64"), std::string::npos) << e.what();
  }
  vs.width = 96;
  vs.preset = "warp-speed";
  EXPECT_THROW(capture::VideoEncoder(d + "/p.mp4", vs), InputError);
}

TEST(Video, KilledWriterLeavesDecodableFile) {
  // A child process encodes 60 frames (keyframe every 10) and dies without finishing the file:
  // the fragments written before it died decode.
  const std::string d = tmpdir("video-kill");
  const std::string path = d + "/killed.mp4";
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    capture::VideoSettings vs;
    vs.width = 96;
    vs.height = 64;
    vs.fps = 10;
    vs.preset = "ultrafast";
    auto* enc = new capture::VideoEncoder(path, vs);  // never finished
    for (int f = 0; f < 60; ++f) enc->add(pattern(96, 64, f));
    _exit(0);
  }
  int st = 0;
  waitpid(pid, &st, 0);
  const std::string p = probe(path);
  int w = 0, h = 0, n = 0, num = 0, den = 0;
  ASSERT_EQ(std::sscanf(p.c_str(), "%d,%d,%d/%d,%d", &w, &h, &num, &den, &n), 5) << p;
  EXPECT_EQ(w, 96);
  EXPECT_GE(n, 30) << "complete fragments should hold most frames";
  EXPECT_LE(n, 60);
  // Full decode without errors.
  EXPECT_EQ(sh("ffmpeg -v error -i '" + path + "' -f null -"), "");
}

namespace {
FrameSnapshot synthetic(double t, std::shared_ptr<const SurfaceMesh> hull) {
  FrameSnapshot s;
  s.t = t;
  s.position = Vec3(0.1 * t, -0.2, 0.01 * std::sin(t));
  s.orientation = Quat(Eigen::AngleAxisd(0.1 * t, Vec3(0.3, 1, 0).normalized()));
  s.hull = std::move(hull);
  s.hull_radius = 0.25;
  s.pendulum = true;
  s.pendulum_pivot = Vec3(1, 2, 3);
  s.pendulum_bob = Vec3(4, 5, 6 + t);
  s.pendulum_axis = Vec3(0, 0.1, 1).normalized();
  s.pendulum_mass = 1.25;
  s.eta7 = 0.3 * t, s.eta7_dot = -0.7;
  s.waves.amplitude = 0.03, s.waves.k = 3.26, s.waves.omega = 5.65, s.waves.t = t;
  s.waves.direction = Vec2(0.6, 0.8);
  s.wave_frequency_hz = 0.9, s.wave_amplitude = 0.032, s.clutch_torque = 0.17;
  s.pto_power = 0.01 * t, s.mean_power = 0.02, s.energy_absorbed = 0.5 * t;
  s.hydro_model = "prescribed";
  s.markers = {Vec3(1, 2, 0), Vec3(1.5, 2, 0.01 * t)};
  s.free_surface.nx = 3;
  s.free_surface.ny = 2;
  for (int i = 0; i < 6; ++i) {
    s.free_surface.nodes.emplace_back(i, 0.5 * i, 0.001 * t);
    s.free_surface.sources.emplace_back(i, 0.5 * i, 0.2);
    s.free_surface.disturbance_eta.push_back(0.01 * i * t);
    s.free_surface.disturbance_phi.push_back(-0.02 * i);
  }
  s.free_surface.triangles = {{0, 1, 4}, {0, 4, 3}};
  if (t > 0.25) s.free_surface.triangles.push_back({1, 2, 5});  // topology change once
  s.wetted.push_back({{Vec3(0, 0, -0.1), Vec3(0.1, 0, -0.1), Vec3(0, 0.1, -0.1)}, 1234.5});
  return s;
}

void expect_same(const FrameSnapshot& a, const FrameSnapshot& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.orientation.coeffs(), b.orientation.coeffs());
  EXPECT_EQ(a.pendulum_bob, b.pendulum_bob);
  EXPECT_EQ(a.pendulum_axis, b.pendulum_axis);
  EXPECT_EQ(a.eta7, b.eta7);
  EXPECT_EQ(a.waves.t, b.waves.t);
  EXPECT_EQ(a.waves.direction, b.waves.direction);
  EXPECT_EQ(a.energy_absorbed, b.energy_absorbed);
  EXPECT_EQ(a.hydro_model, b.hydro_model);
  EXPECT_EQ(a.markers, b.markers);
  EXPECT_EQ(a.free_surface.nx, b.free_surface.nx);
  EXPECT_EQ(a.free_surface.nodes, b.free_surface.nodes);
  EXPECT_EQ(a.free_surface.sources, b.free_surface.sources);
  EXPECT_EQ(a.free_surface.disturbance_eta, b.free_surface.disturbance_eta);
  EXPECT_EQ(a.free_surface.disturbance_phi, b.free_surface.disturbance_phi);
  EXPECT_EQ(a.free_surface.triangles, b.free_surface.triangles);
  ASSERT_EQ(a.wetted.size(), b.wetted.size());
  EXPECT_EQ(a.wetted[0].polygon, b.wetted[0].polygon);
  EXPECT_EQ(a.wetted[0].pressure, b.wetted[0].pressure);
  ASSERT_TRUE(b.hull);
  EXPECT_EQ(a.hull->vertices, b.hull->vertices);
  EXPECT_EQ(a.hull->triangles, b.hull->triangles);
}
}  // namespace

TEST(Record, RoundTripEveryField) {
  const std::string d = tmpdir("record");
  auto hull =
      std::make_shared<SurfaceMesh>(geom::make_hemisphere_hull(0.25, 0.1, 8, 4).triangles());
  std::vector<FrameSnapshot> frames;
  for (int k = 0; k < 10; ++k) frames.push_back(synthetic(k / 20.0, hull));
  {
    capture::RunRecorder rec(d, 20);
    for (const auto& f : frames) rec.add(f);
    rec.finish();
  }
  capture::RunReader rd(d);
  EXPECT_EQ(rd.fps(), 20);
  ASSERT_EQ(rd.frames(), 10);
  for (long k : {9L, 0L, 3L, 6L, 7L}) expect_same(frames[static_cast<size_t>(k)], rd.frame(k));
}

TEST(Record, CorruptOrCutFilesAreReportedNotDrawn) {
  // Every record carries a CRC-32 and the file an end record: a flipped bit in a float, a cut
  // and an unfinished recording are refused with the file, the record and the byte named.
  const std::string d = tmpdir("record-cut");
  auto hull =
      std::make_shared<SurfaceMesh>(geom::make_hemisphere_hull(0.25, 0.1, 8, 4).triangles());
  const std::string f = d + "/" + capture::kRecordFile;
  {
    capture::RunRecorder rec(d, 20);
    for (int k = 0; k < 10; ++k) rec.add(synthetic(k / 20.0, hull));
  }
  EXPECT_FALSE(fs::exists(f)) << "an unfinished recording leaves no file under the final name";
  EXPECT_FALSE(fs::exists(f + ".tmp"));
  {
    capture::RunRecorder rec(d, 20);
    for (int k = 0; k < 10; ++k) rec.add(synthetic(k / 20.0, hull));
    rec.finish();
  }
  std::string good;
  {
    std::ifstream in(f, std::ios::binary);
    good.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  auto error_with = [&](const std::string& bytes) {
    std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
    return bs::test::error_of([&] {
      capture::RunReader rd(d);
      for (long k = 0; k < rd.frames(); ++k) rd.frame(k);
    });
  };
  EXPECT_EQ(error_with(good), "");
  // One bit of the last frame's time (a double in the middle of the file).
  std::string flipped = good;
  flipped[flipped.size() - 400] ^= 0x10;
  EXPECT_NE(error_with(flipped).find("checksum mismatch"), std::string::npos);
  EXPECT_NE(error_with(flipped).find("at byte"), std::string::npos);
  EXPECT_NE(error_with(good.substr(0, good.size() - 40)).find("cut short"), std::string::npos);
  // Cut exactly before the end record: every frame record whole, still refused.
  const size_t end_record = 9 + 8 + 1 + 4;
  EXPECT_NE(error_with(good.substr(0, good.size() - end_record)).find("no end record"),
            std::string::npos);
  EXPECT_NE(error_with(good + "x").find("after the end record"), std::string::npos);
  std::string v1 = good;
  v1[8] = 1;
  EXPECT_NE(error_with(v1).find("older buoyscope"), std::string::npos);
  EXPECT_NE(error_with("BSREC999").find("bad magic"), std::string::npos);
  EXPECT_THROW(capture::RunReader{d + "/nowhere"}, InputError);
  // A partial recording (the run stopped early) reads back, marked.
  {
    capture::RunRecorder rec(d, 20);
    for (int k = 0; k < 3; ++k) rec.add(synthetic(k / 20.0, hull));
    rec.finish(true);
  }
  capture::RunReader rd(d);
  EXPECT_TRUE(rd.partial());
  EXPECT_EQ(rd.frames(), 3);
}

TEST(Record, RecordingDoesNotChangeTheRun) {
  // Same steps and samples with and without the recorder; frames at exactly k / fps.
  Scenario p =
      Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml");
  auto model = std::make_shared<const Model>(Model::build(p, "default.toml"));
  std::vector<Sample> plain, rec_samples;
  Simulation a(model), b(model);
  a.advance_to(
      1.0, 20, [&](const Sample& s) { plain.push_back(s); }, true);
  a.advance_to(2.0, 20, [&](const Sample& s) { plain.push_back(s); });
  const std::string d = tmpdir("record-sim");
  {
    capture::RunRecorder rec(d, 12);
    rec.advance(
        b, 1.0, 20, [&](const Sample& s) { rec_samples.push_back(s); }, true);
    rec.advance(b, 2.0, 20, [&](const Sample& s) { rec_samples.push_back(s); });
    rec.finish();
  }
  ASSERT_EQ(plain.size(), rec_samples.size());
  for (size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(plain[i].t, rec_samples[i].t);
    EXPECT_EQ(plain[i].position, rec_samples[i].position);
    EXPECT_EQ(plain[i].eta7, rec_samples[i].eta7);
  }
  EXPECT_EQ(a.state().y, b.state().y);
  capture::RunReader rd(d);
  ASSERT_EQ(rd.frames(), 25);  // k = 0..24 at 12 frames/s up to 2 s
  for (long k = 0; k < 25; ++k) EXPECT_DOUBLE_EQ(rd.frame(k).t, k / 12.0);
}

TEST(Video, ColoursSurviveEncoding) {
  // BT.709 limited-range conversion and its tags: ffmpeg decodes our frame back to the same
  // colours (mean absolute error over RGB < 3 levels; chroma subsampling blurs the edges only).
  const std::string d = tmpdir("video-colour");
  capture::VideoSettings vs;
  vs.width = 128;
  vs.height = 96;
  vs.fps = 10;
  vs.crf = 10;
  const Image src = pattern(128, 96);
  {
    capture::VideoEncoder enc(d + "/c.mp4", vs);
    for (int f = 0; f < 5; ++f) enc.add(src);
  }
  EXPECT_EQ(sh("ffmpeg -v error -y -i '" + d + "/c.mp4' -vframes 1 '" + d + "/c.png'"), "");
  const Image back = capture::read_png(d + "/c.png");
  ASSERT_EQ(back.width, 128);
  double sum = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 128; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(back.pixel(x, y)[c] - src.pixel(x, y)[c]);
  EXPECT_LT(sum / (128 * 96 * 3), 3.0);
  EXPECT_EQ(sh("ffprobe -v error -show_entries stream=color_space,color_range -of csv=p=0 '" + d +
               "/c.mp4'"),
            "tv,bt709\n");
}
