// The renderer's own single-sample target of the scene (colour texture + depth-stencil), where
// the scene is drawn for the post-process anti-aliasing (a GL pass, or read back for the CPU's).
#pragma once

#include <glad/gl.h>

namespace bs::render {

class SceneTarget {
 public:
  SceneTarget() = default;
  ~SceneTarget() { free(); }
  SceneTarget(const SceneTarget&) = delete;
  SceneTarget& operator=(const SceneTarget&) = delete;

  // Binds the target (w x h), made on first use or a size change. The depth-stencil buffer of
  // target_fb (the framebuffer the frame ends in), when it has one of this size, is shared: the
  // lines drawn there after the filter then test against the scene without a copy.
  void bind(int w, int h, GLuint target_fb);
  // Whether the scene's depth is its own (not target_fb's): then it must be copied over.
  bool own_depth() const { return depth_attached_ == depth_; }
  GLuint framebuffer() const { return fbo_; }
  GLuint color() const { return color_; }
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  void free();
  GLuint fbo_ = 0, color_ = 0, depth_ = 0, depth_attached_ = 0;
  int w_ = 0, h_ = 0;
};

}  // namespace bs::render
