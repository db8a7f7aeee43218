// The headless renderer: its context (render.backend: OSMesa or EGL), Renderer, offscreen
// target, CPU post-process (see renderer.hpp).
#include <glad/gl.h>

#include <memory>
#include <utility>

#include "render/gl_context.hpp"
#include "render/pass_timer.hpp"
#include "render/renderer.hpp"

namespace bs::render {

struct FrameRenderer::Impl {
  explicit Impl(GlBackend backend) : ctx(make_headless_context(backend)) {}
  std::unique_ptr<GlContext> ctx;  // made current before the Renderer's GL objects
  Renderer renderer;
  std::unique_ptr<OffscreenTarget> target;
  PassTimes* profile = nullptr;
  bool cpu_post = true;
  std::shared_ptr<const SkyImage> sky;  // of the last view (kept while its orientation holds)
  RawFrame raw;                         // render()'s own
};

void FrameRenderer::set_cpu_post(bool on) {
  impl_->cpu_post = on;
}

void FrameRenderer::set_profile(PassTimes* p) {
  impl_->profile = p;
  impl_->renderer.set_profile(p);
}

FrameRenderer::FrameRenderer(GlBackend backend) : impl_(std::make_unique<Impl>(backend)) {}
FrameRenderer::~FrameRenderer() = default;

std::string FrameRenderer::context_description() const {
  return impl_->ctx->description();
}

void FrameRenderer::make_current() {
  impl_->ctx->make_current();
}

void FrameRenderer::render_raw(const FrameSnapshot& s, const RenderOptions& o, RawFrame& out,
                               const Overlay& overlay) {
  Impl& d = *impl_;
  d.ctx->make_current();
  auto& t = d.target;
  if (!t || t->width() != o.width || t->height() != o.height || t->requested_samples() != o.msaa)
    t = std::make_unique<OffscreenTarget>(o.width, o.height, o.msaa);
  t->bind();
  d.renderer.set_post_on_cpu(d.cpu_post);
  d.renderer.draw(s, o, o.width, o.height);
  if (overlay) overlay();
  out.width = o.width;
  out.height = o.height;
  Lap lap(d.profile);
  const Renderer::PendingPost& post = d.renderer.pending_post();
  if (!post.pending) {  // the GL made the whole picture
    out.sky.reset();
    out.scene.clear();
    out.overlay.clear();
    t->resolve();
    lap(&PassTimes::resolve);
    t->read_resolved(out.done);
    lap(&PassTimes::readback);
    return;
  }
  const Vec3 sun = Renderer::sun_dir();
  if (!d.sky || !sky_fits(*d.sky, post.sky_rays, o.width, o.height, sun))
    d.sky = make_sky_image(post.sky_rays, o.width, o.height, sun);
  out.sky = d.sky;
  out.filter = post.filter;
  d.renderer.read_scene(out.scene);
  // The overlay's rows only (the HUD's panel, or every row with the source mesh's lines).
  auto [first, end] = post.overlay_rows;
  if (overlay) first = 0, end = o.height;  // drawn by the caller: anywhere
  out.overlay_first_row = first;
  if (end > first)
    t->read_unflipped(out.overlay, first, end);
  else
    out.overlay.clear();
  lap(&PassTimes::readback);
}

void FrameRenderer::render(const FrameSnapshot& s, const RenderOptions& o, Image& out,
                           const Overlay& overlay) {
  RawFrame& raw = impl_->raw;
  render_raw(s, o, raw, overlay);
  if (!raw.sky) {  // finished by the GL: hand it over (and keep the caller's buffer for the next)
    std::swap(out, raw.done);
    return;
  }
  Lap lap(impl_->profile);
  compose_frame(raw, out);
  lap(&PassTimes::aa);
}

Image FrameRenderer::render(const FrameSnapshot& s, const RenderOptions& o) {
  Image img;
  render(s, o, img);
  return img;
}

}  // namespace bs::render
