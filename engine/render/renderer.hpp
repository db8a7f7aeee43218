// The scene renderer: draws one FrameSnapshot (and nothing else) with OpenGL 3.3 core into the
// currently bound framebuffer. Context creation is elsewhere (gl_context.hpp), so the explorer's
// GLFW window and the headless OSMesa path share this code.
//
// Draw order (chosen for correct blending without sorting): hull (opaque/cut-away) and then the
// pendulum and markers (opaque: their pixels hidden by the hull fail the depth test unshaded), or
// for a transparent hull the pendulum first and the hull's wetted part over it -> water near field
// (an incident-wave grid with its wireframe drawn on it) and far field (translucent) ->
// source-mesh wireframe and points -> dry hull part (transparent style) -> sky put under all of it
// (the alpha channel holds the coverage; with fxaa in the same full-screen pass as the
// post-process anti-aliasing: the scene was drawn into the renderer's own texture, now filtered
// into the bound framebuffer; the wireframe and points come after the filter, which would blur
// them, depth-tested against the scene's depth) -> HUD. Single-sampled, lines and point edges are
// drawn with their coverage (smooth).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "render/camera.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/post_process.hpp"
#include "scene/snapshot.hpp"

namespace bs::render {

// How the hull is drawn: with the wedge facing the camera cut away, translucent (its wetted part
// under the water, its dry part over it) or opaque. render.hull_style names them.
enum class HullStyle { Cutaway, Transparent, Opaque };
// "cutaway" | "transparent" | "opaque"; anything else is an InputError naming the choices.
HullStyle hull_style_from_name(const std::string& name);
const char* hull_style_name(HullStyle style);

struct RenderOptions {
  // The headless context a FrameRenderer for these options is made with (render.backend).
  GlBackend backend = GlBackend::Auto;
  int width = 1280, height = 720;
  int msaa = 1;      // multisample count of the target (OffscreenTarget); > 1 turns fxaa off
  bool fxaa = true;  // post-process anti-aliasing of the scene (not the HUD) when msaa == 1
  bool hud = true;
  HullStyle hull_style = HullStyle::Cutaway;
  bool wireframe = true;
  double surface_half_width = 0;  // 0 = max(4 R, wavelength / 2)
  int surface_cells = 48;
  CameraSpec camera;
  // Same-scene overlay (the explorer with several recorded runs): each body (hull, pendulum,
  // markers) of `bodies` is drawn into this frame's scene in its tint (topside and bob colour);
  // water, sky and free surface are the frame's own. `tint` (when set) colours the frame's own
  // body the same way. Empty / unset: the frame as always.
  struct Body {
    const FrameSnapshot* snap = nullptr;
    Vec3 tint = Vec3::Ones();
  };
  std::vector<Body> bodies;
  std::optional<Vec3> tint;

  // [render] and [render.camera] of a scenario (hull_radius scales the camera presets).
  static RenderOptions from_params(const Scenario& p, double hull_radius);
};

class Hud;

// Seconds spent in each pass, accumulated over frames while profiling is on (the renderer then
// waits for the GL after every pass: profiling slows frames down, it is for bench_render). Each
// pass has its wall time and the process CPU time (all threads, llvmpipe's included: less
// sensitive to other load on the machine).
struct PassTime {
  double wall = 0, cpu = 0;
};
struct PassTimes {
  PassTime clear, sky, bodies, water_near, water_far, wireframe, aa, hud, resolve, readback;
  long frames = 0;
};

class Renderer {
 public:
  Renderer();  // needs a current context with GL loaded (load_gl)
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draw the scene and (when o.hud) the overlay into the bound framebuffer, viewport w x h.
  void draw(const FrameSnapshot& s, const RenderOptions& o, int w, int h);
  void draw(const FrameSnapshot& s, const View& v, const RenderOptions& o, int w, int h);
  // nullptr = no profiling (default).
  void set_profile(PassTimes* p);
  // Off-screen use (FrameRenderer): single-sampled frames leave the post-process (the sky put
  // under the scene, and with fxaa the edge filter) to the caller's CPU (post_process.hpp). draw()
  // then puts the scene into the renderer's own texture (read_scene) and only the overlay -
  // source-mesh lines, HUD - into the bound framebuffer, over transparent black; pending_post()
  // says so, until the next draw, with what the post-process needs.
  void set_post_on_cpu(bool on);
  struct PendingPost {
    bool pending = false;                    // the last draw left its post-process to the caller
    bool filter = true;                      // the edge filter asked for (RenderOptions::fxaa)
    Mat4f sky_rays = Mat4f::Identity();      // the view's sky (render::sky_rays)
    std::pair<int, int> overlay_rows{0, 0};  // rows the overlay drew on, [first, end), GL order
  };
  const PendingPost& pending_post() const;
  void read_scene(std::vector<std::uint8_t>& rgba) const;  // RGBA8, GL rows (bottom-up)
  static Vec3 sun_dir();                                   // unit vector toward the sun

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Multisampled colour+depth framebuffer with a single-sample resolve target and readback: where
// every frame is drawn, headless (FrameRenderer) or in the explorer window (resolved into the
// window's framebuffer), so both give the same pixels.
class OffscreenTarget {
 public:
  OffscreenTarget(int width, int height, int samples);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;
  void bind();                     // draw into it
  void read(Image& out);           // resolve, read back, flip rows to top-down
  void resolve();                  // into the single-sample target
  void read_resolved(Image& out);  // read back (after resolve), flip rows to top-down
  // Resolved (when multisampled) and read back in GL row order (bottom-up), rows [first, end)
  // (end < 0: to the top).
  void read_unflipped(std::vector<std::uint8_t>& rgba, int first_row = 0, int end_row = -1);
  // Resolve into another framebuffer (0: the window's), its lower-left corner at (x, y) there.
  void resolve_to(unsigned framebuffer, int x = 0, int y = 0);
  int width() const { return w_; }
  int height() const { return h_; }
  int samples() const { return samples_; }
  int requested_samples() const { return requested_; }

 private:
  unsigned fbo_ms_ = 0, color_ms_ = 0, depth_ms_ = 0, fbo_ = 0, color_ = 0;
  int w_, h_, samples_, requested_;
};

// Headless renderer: a context of its own (OSMesa or EGL, render.backend; fixed for its life),
// the Renderer and an offscreen target sized on demand.
class FrameRenderer {
 public:
  explicit FrameRenderer(GlBackend backend = GlBackend::Auto);
  ~FrameRenderer();
  // Render one frame at o.width x o.height. `overlay` (optional) draws more GL over the frame
  // after the HUD (the scripted capture's panel), the target bound, ImGui-style "over" blending.
  using Overlay = std::function<void()>;
  void render(const FrameSnapshot& s, const RenderOptions& o, Image& out,
              const Overlay& overlay = {});
  Image render(const FrameSnapshot& s, const RenderOptions& o);
  // The GL part of render(): compose_frame(out, image) finishes it, on any thread (render() does
  // both). The frame owns its pixels; its sky is shared between frames of one camera orientation.
  void render_raw(const FrameSnapshot& s, const RenderOptions& o, RawFrame& out,
                  const Overlay& overlay = {});
  void make_current();  // its context (for GL objects made by the overlay's owner)
  // The post-process anti-aliasing on the CPU (default) or in a GL pass (the explorer window's
  // way; for the tests and the benchmark that compare the two).
  void set_cpu_post(bool on);
  std::string context_description() const;
  // Per-pass wall times accumulate into *p (nullptr: off); see PassTimes.
  void set_profile(PassTimes* p);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bs::render
