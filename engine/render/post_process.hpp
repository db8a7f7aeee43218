// The post-process of an off-screen frame on the CPU: the sky put under the scene, the edge filter
// of shaders/fxaa.frag, the overlay (source-mesh lines, HUD) laid over, rows flipped top-down.
// Off-screen, the "GPU" is llvmpipe on the same cores, where a full-screen pass pays for the
// rasterizer's generality; this fixed filter written for the CPU costs a fraction of it, needs no
// GL, and can run on another thread than the GL (capture::run_render_job composes on its writer
// thread, so the next frame renders meanwhile). The explorer's window keeps the GL pass; the two
// agree within rounding (tests/render: Render.CpuPostProcessMatchesTheGlPass).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "render/camera.hpp"
#include "render/image.hpp"

namespace bs::render {

// The sky of shaders/common.glsl's sky_color behind every pixel of a view, finished (display
// gamma), in GL row order (bottom-up). It depends on the view's orientation and projection
// only (not on the eye's position), so a render with a fixed camera orientation makes it once.
struct SkyImage {
  int width = 0, height = 0;
  Mat4f rays = Mat4f::Identity();  // sky_rays() of the view it was made for
  Vec3 sun_dir = Vec3::UnitZ();
  std::vector<float> planes;  // row y (GL order) at 4 width y: planes r, g, b, luma of width each
};
// The inverse of proj * view with the view's translation left out: what the sky depends on.
Mat4f sky_rays(const Mat4f& view, const Mat4f& proj);
std::shared_ptr<const SkyImage> make_sky_image(const Mat4f& rays, int width, int height,
                                               const Vec3& sun_dir);
bool sky_fits(const SkyImage& sky, const Mat4f& rays, int width, int height, const Vec3& sun_dir);

// A frame between the GL and the finished picture.
struct RawFrame {
  int width = 0, height = 0;
  // Post-process pending (sky != null): the scene (premultiplied colour, alpha = coverage, sky
  // missing) and the overlay drawn after the filter (premultiplied; its rows from
  // overlay_first_row on, as many as it holds; empty = none), both RGBA8 in GL row order
  // (bottom-up).
  std::vector<std::uint8_t> scene, overlay;
  int overlay_first_row = 0;
  std::shared_ptr<const SkyImage> sky;
  bool filter = true;  // the edge filter (fxaa); off: the sky put under only
  // No post-process pending (sky == null): the finished frame, top-down.
  Image done;
};

// The finished frame of `raw` (top-down RGBA8, alpha 255 where the post-process ran).
void compose_frame(const RawFrame& raw, Image& out);

}  // namespace bs::render
