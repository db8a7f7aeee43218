// OpenGL context creation, kept apart from drawing. Drawing code reaches
// GL only through the glad function pointers loaded from the active context, so the same Renderer
// runs in the headless OSMesa context below and in a GLFW window (the explorer builds its own
// context and calls load_gl(glfwGetProcAddress)).
#pragma once

#include <memory>
#include <string>
#include <vector>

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

// Headless OpenGL through EGL with no window system: on a GPU (EGL_EXT_platform_device, a
// device that is not Mesa's software one) when there is one, else Mesa's surfaceless platform
// (llvmpipe, the same rasterizer as OSMesa). Drawing goes to framebuffer objects.
class EglContext : public GlContext {
 public:
  EglContext();  // creates, makes current and loads GL; throws InputError on failure
  ~EglContext() override;
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  void make_current() override;
  std::string description() const override { return description_; }
  // Whether EGL offers a GPU device (what "auto" picks EGL for).
  static bool gpu_present();

 private:
  void* dpy_ = nullptr;  // EGLDisplay
  void* ctx_ = nullptr;  // EGLContext
  std::string description_;
};

// The headless context of render.backend (MuJoCo's MUJOCO_GL idea): "osmesa", "egl", or "auto"
// (EGL when it offers a GPU device, else OSMesa).
enum class GlBackend { Auto, OsMesa, Egl };
const std::vector<std::string>& gl_backend_names();       // "auto", "osmesa", "egl"
GlBackend gl_backend_from_name(const std::string& name);  // InputError for another name
std::unique_ptr<GlContext> make_headless_context(GlBackend backend);

}  // namespace bs::render
