// The CPU post-process (render/post_process.cpp) on hand-made frames, no GL: the sky under a
// transparent scene, flat regions passed unchanged, the edge filter's result on a lone pixel
// worked out by hand from fxaa.frag, the overlay laid over, rows flipped, and the sky kept for
// a camera that only moves.
#include "render/post_process.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.hpp"

using namespace bs;
using namespace bs::render;

namespace {

// A w x h frame with a plain sky of the given colour (luma computed as the filter does).
RawFrame frame(int w, int h, float sky_level) {
  RawFrame f;
  f.width = w;
  f.height = h;
  f.scene.assign(static_cast<size_t>(w) * h * 4, 0);
  auto sky = std::make_shared<SkyImage>();
  sky->width = w;
  sky->height = h;
  sky->planes.assign(static_cast<size_t>(w) * h * 4, sky_level);
  f.sky = sky;
  return f;
}

void set(RawFrame& f, int x, int gl_row, std::uint8_t r, std::uint8_t g, std::uint8_t b,
         std::uint8_t a) {
  std::uint8_t* p = &f.scene[(static_cast<size_t>(gl_row) * f.width + x) * 4];
  p[0] = r;
  p[1] = g;
  p[2] = b;
  p[3] = a;
}

}  // namespace

TEST(PostProcess, SkyUnderATransparentSceneRowsTopDown) {
  RawFrame f = frame(8, 6, 0.5f);
  // GL row 0 is the bottom: an opaque red pixel there lands in the image's last row.
  set(f, 3, 0, 255, 0, 0, 255);
  f.filter = false;
  Image out;
  compose_frame(f, out);
  ASSERT_EQ(out.width, 8);
  ASSERT_EQ(out.height, 6);
  EXPECT_EQ(out.pixel(3, 5)[0], 255);
  EXPECT_EQ(out.pixel(3, 5)[1], 0);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(out.pixel(x, y)[c], 128);  // 0.5 * 255 rounded
  EXPECT_EQ(out.pixel(0, 0)[3], 255);
  // Half coverage: premultiplied colour plus half the sky.
  set(f, 1, 2, 100, 100, 100, 128);
  compose_frame(f, out);
  const double expect = 100 + (1 - 128 / 255.0) * 0.5 * 255;
  EXPECT_NEAR(out.pixel(1, 3)[0], expect, 0.51);
}

TEST(PostProcess, FlatRegionsPassAndALonePixelHalves) {
  RawFrame f = frame(9, 9, 0.0f);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x) set(f, x, y, 40, 40, 40, 255);  // opaque, flat
  Image out;
  compose_frame(f, out);
  for (size_t i = 0; i < out.rgba.size(); i += 4) EXPECT_EQ(out.rgba[i], 40);
  // A lone white pixel on black: its four taps are equal, so the contrast along y (0) is not
  // below the one along x (0) and it is averaged with its east and west neighbours: half white.
  // Its neighbours see the contrast across their line to it and average along the other axis,
  // with black: unchanged.
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x) set(f, x, y, 0, 0, 0, 255);
  set(f, 4, 4, 255, 255, 255, 255);
  compose_frame(f, out);
  EXPECT_EQ(out.pixel(4, 4)[0], 128);  // 0.5 * 255 rounded
  EXPECT_EQ(out.pixel(5, 4)[0], 0);
  EXPECT_EQ(out.pixel(4, 3)[0], 0);
  // Without the filter it stays white.
  f.filter = false;
  compose_frame(f, out);
  EXPECT_EQ(out.pixel(4, 4)[0], 255);
}

TEST(PostProcess, OverlayOverTheFilteredPicture) {
  RawFrame f = frame(4, 4, 0.0f);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) set(f, x, y, 200, 200, 200, 255);
  f.overlay.assign(f.scene.size(), 0);
  // Premultiplied half-opaque black at GL row 1, x 2: halves the picture there.
  f.overlay[(1 * 4 + 2) * 4 + 3] = 128;
  Image out;
  compose_frame(f, out);
  EXPECT_NEAR(out.pixel(2, 2)[0], 200 * (1 - 128 / 255.0), 0.51);
  EXPECT_EQ(out.pixel(1, 2)[0], 200);
  // An overlay of GL row 1 alone (overlay_first_row): the same picture.
  f.overlay.erase(f.overlay.begin(), f.overlay.begin() + 4 * 4);
  f.overlay.resize(4 * 4);
  f.overlay_first_row = 1;
  Image part;
  compose_frame(f, part);
  EXPECT_EQ(part.rgba, out.rgba);
}

TEST(PostProcess, SkyKeptWhileOnlyTheEyeMoves) {
  const Mat4f proj = perspective(40 * kDegToRad, 16.0 / 9, 0.1, 4000);
  const Mat4f a = look_at(Vec3(3, -2, 1), Vec3(0, 0, 0), Vec3::UnitZ());
  const Mat4f b = look_at(Vec3(5, 1, 1), Vec3(2, 3, 0), Vec3::UnitZ());   // translated
  const Mat4f c = look_at(Vec3(3, -2, 2), Vec3(0, 0, 0), Vec3::UnitZ());  // another direction
  const Vec3 sun = Vec3(1, 0, 1).normalized();
  const auto sky = make_sky_image(sky_rays(a, proj), 64, 36, sun);
  EXPECT_TRUE(sky_fits(*sky, sky_rays(b, proj), 64, 36, sun));
  EXPECT_FALSE(sky_fits(*sky, sky_rays(c, proj), 64, 36, sun));
  EXPECT_FALSE(sky_fits(*sky, sky_rays(a, proj), 64, 32, sun));
  // The camera looks 15 deg down with a 40 deg field: the top row sees the sky above the
  // horizon, the bottom row the deep colour below it (sky_color), darker; luma planes filled.
  const size_t w = 64;
  const float* top = sky->planes.data() + 4 * w * 35;
  const float* bottom = sky->planes.data();
  EXPECT_GT(top[2 * w], bottom[2 * w] + 0.2f);
  EXPECT_NEAR(top[3 * w], 0.299f * top[0] + 0.587f * top[w] + 0.114f * top[2 * w], 1e-6);
}

TEST(PostProcess, FinishedFramePassesThrough) {
  RawFrame f;
  f.width = 2;
  f.height = 2;
  f.done = Image(2, 2);
  f.done.rgba[0] = 7;
  Image out;
  compose_frame(f, out);
  EXPECT_EQ(out.rgba, f.done.rgba);
}
