// The multisampled offscreen target with its resolve and readback (see renderer.hpp).
#include <glad/gl.h>

#include <algorithm>
#include <stdexcept>

#include "render/gl_util.hpp"
#include "render/renderer.hpp"

namespace bs::render {

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : w_(width), h_(height), samples_(samples), requested_(samples) {
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples, 1, std::max(1, static_cast<int>(max_samples)));
  glGenFramebuffers(1, &fbo_ms_);
  glGenRenderbuffers(1, &color_ms_);
  glGenRenderbuffers(1, &depth_ms_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_ms_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_ > 1 ? samples_ : 0, GL_RGBA8, w_, h_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_ms_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_ > 1 ? samples_ : 0,
                                   GL_DEPTH24_STENCIL8, w_, h_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_ms_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_ms_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth_ms_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL: multisampled framebuffer incomplete");
  glGenFramebuffers(1, &fbo_);
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w_, h_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL: resolve framebuffer incomplete");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

OffscreenTarget::~OffscreenTarget() {
  glDeleteFramebuffers(1, &fbo_ms_);
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &color_ms_);
  glDeleteRenderbuffers(1, &depth_ms_);
  glDeleteRenderbuffers(1, &color_);
}

void OffscreenTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_ms_);
  glViewport(0, 0, w_, h_);
}

void OffscreenTarget::resolve() {
  resolve_to(fbo_);
}

void OffscreenTarget::resolve_to(unsigned framebuffer, int x, int y) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_ms_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  glBlitFramebuffer(0, 0, w_, h_, x, y, x + w_, y + h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void OffscreenTarget::read(Image& out) {
  resolve_to(fbo_);
  read_resolved(out);
}

void OffscreenTarget::read_unflipped(std::vector<std::uint8_t>& rgba, int first_row, int end_row) {
  if (samples_ > 1) resolve_to(fbo_);
  first_row = std::clamp(first_row, 0, h_);
  end_row = end_row < 0 ? h_ : std::clamp(end_row, first_row, h_);
  rgba.resize(static_cast<size_t>(w_) * static_cast<size_t>(end_row - first_row) * 4);
  read_rows(samples_ > 1 ? fbo_ : fbo_ms_, w_, first_row, end_row - first_row, rgba.data());
}

void OffscreenTarget::read_resolved(Image& out) {
  if (out.width != w_ || out.height != h_) out = Image(w_, h_);
  read_rows(fbo_, w_, 0, h_, out.rgba.data());
  // GL rows are bottom-up.
  const size_t row = static_cast<size_t>(w_) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < h_ / 2; ++y) {
    std::uint8_t* a = &out.rgba[static_cast<size_t>(y) * row];
    std::uint8_t* b = &out.rgba[static_cast<size_t>(h_ - 1 - y) * row];
    std::copy(a, a + row, tmp.data());
    std::copy(b, b + row, a);
    std::copy(tmp.data(), tmp.data() + row, b);
  }
}

}  // namespace bs::render
