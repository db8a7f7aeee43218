// Declarations of the [render] and [render.camera] parameters (renderer and capture read them;
// declared in core so that scenario files validate even in builds without the renderer).
// Camera keys at their declared defaults take the preset's value; any other value wins.
#include "core/param_decl.hpp"

namespace bs {

void declare_render_params(ParamTable& t) {
  using namespace decl;
  integer(t, "render.width", 1280, 16, 8192, "image width in pixels (even for MP4 video)");
  integer(t, "render.height", 720, 16, 8192, "image height in pixels (even for MP4 video)");
  real(t, "render.fps", "1/s", 30.0, 1.0, 240.0, "frames per second; frame k shows t = k / fps");
  real(t, "render.start", "s", 0.0, 0.0, 1e6, "time of the first frame");
  real(t, "render.duration", "s", 0.0, 0.0, 1e6, "rendered time span (0 = up to solver.duration)");
  integer(t, "render.msaa", 1, 1, 16,
          "multisample anti-aliasing samples (1 = off; more than 1 replaces render.fxaa)");
  flag(t, "render.fxaa", true,
       "post-process (FXAA-type) anti-aliasing of the scene when render.msaa = 1; far cheaper "
       "than multisampling on the software renderer");
  flag(t, "render.hud", true, "draw the overlay with time, wave frequency, torque and power");
  choice(t, "render.hull_style", "cutaway", {"cutaway", "transparent", "opaque"},
         "hull drawing: wedge facing the camera cut away, semi-transparent, or solid");
  flag(t, "render.wireframe", true, "draw the free-surface source mesh as wireframe and points");
  real(t, "render.surface_half_width", "m", 0.0, 0.0, 1e4,
       "half width of the near-field surface grid when there is no free-surface solution "
       "(0 = automatic: max(4 R, half a wavelength))");
  integer(t, "render.surface_cells", 48, 2, 1000, "cells per side of that near-field grid");
  text(t, "render.video", "video.mp4", "MP4 file name inside the output folder (\"\" = no video)");
  choice(t, "render.video_preset", "veryfast",
         {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower",
          "veryslow"},
         "x264 speed/size preset");
  integer(t, "render.video_crf", 20, 0, 51, "x264 constant rate factor (0 = lossless, 51 = worst)");
  integer(t, "render.png_every", 0, 0, 100000000,
          "write every N-th frame as PNG (0 = none; the CLI's --png-every overrides)");
  choice(t, "render.backend", "auto", {"auto", "osmesa", "egl"},
         "headless OpenGL: osmesa (Mesa on the CPU), egl (a GPU through EGL's device platform, "
         "else Mesa's surfaceless EGL on the CPU) or auto (egl where EGL offers a GPU, else "
         "osmesa); the same frames either way (within the golden images' tolerance)");

  choice(t, "render.camera.preset", "three-quarter",
         {"three-quarter", "side", "top", "follow", "orbit"},
         "camera preset; each looks at the hull wherever it drifts (\"follow\" = "
         "\"three-quarter\"), \"orbit\" uses the values below");
  vec(t, "render.camera.target", "m", {0.0, 0.0, 0.0}, -1e6, 1e6,
      "a fixed point for the camera to look at (given: the view stops following the hull)");
  real(t, "render.camera.azimuth_deg", "deg", -125.0, -360.0, 360.0,
       "direction from the target to the eye, from +x toward +y");
  real(t, "render.camera.elevation_deg", "deg", 16.0, -89.0, 90.0,
       "eye elevation above the horizontal");
  real(t, "render.camera.distance", "m", 0.0, 0.0, 1e5,
       "eye distance from the target (0 = preset: a multiple of the hull radius)");
  real(t, "render.camera.fov_deg", "deg", 40.0, 1.0, 150.0, "vertical field of view");
}

}  // namespace bs
