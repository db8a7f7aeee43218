// OpenGL context creation, kept apart from drawing. Drawing code reaches
// GL only through the glad function pointers loaded from the active context, so the same Renderer
// runs in the headless OSMesa context below and in a GLFW window (the explorer builds its own
// context and calls load_gl(glfwGetProcAddress)).
#pragma once

#include <memory>
#include <string>

namespace bs::render {

using GlProc = void (*)();
using GlGetProc = GlProc (*)(const char* name);

// Load the GL 3.3 core entry points from the current context. Throws InputError (the machine's
// OpenGL: an environment error, exit 2) when the context is older than 3.3 or a function is
// missing. Returns "GL_VERSION / GL_RENDERER".
std::string load_gl(GlGetProc get_proc);

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  virtual std::string description() const = 0;
};

// Headless OpenGL (Mesa llvmpipe) core-profile context. Drawing goes to framebuffer objects
// (see OffscreenTarget); the context's own buffer is a tiny unused one.
class OsMesaContext : public GlContext {
 public:
  OsMesaContext();  // creates, makes current and loads GL; throws InputError on failure
  ~OsMesaContext() override;
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;
  void make_current() override;
  std::string description() const override { return description_; }

 private:
  void* ctx_ = nullptr;
  std::unique_ptr<unsigned char[]> buffer_;
  std::string description_;
};

}  // namespace bs::render
