// EGL headless contexts (no X, no window): the device platform (EGL_EXT_platform_device) on a
// GPU with its driver, Mesa's surfaceless platform (EGL_MESA_platform_surfaceless, llvmpipe)
// otherwise. The context is made current with no surface (EGL_KHR_surfaceless_context): the
// renderer draws into framebuffer objects. Only EGL's headers are included here (they must not
// meet glad's GL header in one translation unit).
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "render/gl_context.hpp"

namespace bs::render {

namespace {

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

template <class F>
F proc(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

// The first device that is not Mesa's software device, EGL_NO_DISPLAY when there is none.
EGLDisplay gpu_display(std::string& device) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_platform_device")) return EGL_NO_DISPLAY;
  auto query_devices = proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto device_string = proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  auto platform_display = proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!query_devices || !device_string || !platform_display) return EGL_NO_DISPLAY;
  EGLint n = 0;
  if (!query_devices(0, nullptr, &n) || n <= 0) return EGL_NO_DISPLAY;
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(n));
  query_devices(n, devices.data(), &n);
  for (EGLint i = 0; i < n; ++i) {
    const char* ext = device_string(devices[static_cast<size_t>(i)], EGL_EXTENSIONS);
    if (has_extension(ext, "EGL_MESA_device_software")) continue;
    EGLDisplay d =
        platform_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<size_t>(i)], nullptr);
    if (d == EGL_NO_DISPLAY) continue;
    const char* file = has_extension(ext, "EGL_EXT_device_drm")
                           ? device_string(devices[static_cast<size_t>(i)], EGL_DRM_DEVICE_FILE_EXT)
                           : nullptr;
    device = "device " + std::to_string(i) + (file ? std::string(" (") + file + ")" : "");
    return d;
  }
  return EGL_NO_DISPLAY;
}

EGLDisplay surfaceless_display() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_MESA_platform_surfaceless")) return EGL_NO_DISPLAY;
  auto platform_display = proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!platform_display) return EGL_NO_DISPLAY;
  return platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
}

[[noreturn]] void fail(const std::string& what) {
  // The machine's EGL, not a bug: an environment error (exit 2, core/error.hpp).
  throw InputError("EGL: " + what +
                   " (render.backend = \"egl\" needs libegl1 with Mesa's EGL, libegl-mesa0, or a "
                   "GPU driver's; render.backend = \"osmesa\" renders on the CPU)");
}

}  // namespace

bool EglContext::gpu_present() {
  std::string device;
  const EGLDisplay d = gpu_display(device);
  return d != EGL_NO_DISPLAY;
}

EglContext::EglContext() {
  std::string where;
  EGLDisplay dpy = gpu_display(where);
  if (dpy == EGL_NO_DISPLAY) {
    dpy = surfaceless_display();
    where = "surfaceless";
  }
  if (dpy == EGL_NO_DISPLAY) fail("no GPU device and no Mesa surfaceless platform");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(dpy, &major, &minor))
    fail("eglInitialize failed on the " + where + " display");
  dpy_ = dpy;
  const char* ext = eglQueryString(dpy, EGL_EXTENSIONS);
  if (!has_extension(ext, "EGL_KHR_surfaceless_context"))
    fail("the " + where + " display cannot make a context current without a surface");
  if (!eglBindAPI(EGL_OPENGL_API)) fail("no desktop OpenGL on the " + where + " display");
  // Any surface type (0: no bit required; the default asks for windows): drawing is to FBOs.
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(dpy, config_attribs, &config, 1, &configs) || configs < 1)
    fail("no OpenGL configuration on the " + where + " display");
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    3,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  ctx_ = eglCreateContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
  if (ctx_ == EGL_NO_CONTEXT) fail("cannot create an OpenGL 3.3 core context (" + where + ")");
  make_current();
  description_ = "EGL " + where + " " + load_gl(reinterpret_cast<GlGetProc>(&eglGetProcAddress));
}

EglContext::~EglContext() {
  if (dpy_) {
    eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (ctx_) eglDestroyContext(dpy_, ctx_);
    eglTerminate(dpy_);
  }
}

void EglContext::make_current() {
  if (!eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_))
    throw InputError("EGL: eglMakeCurrent failed");
}

}  // namespace bs::render
