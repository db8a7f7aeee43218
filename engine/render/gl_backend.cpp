// The headless context of render.backend; see gl_context.hpp.
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "render/gl_context.hpp"

namespace bs::render {

const std::vector<std::string>& gl_backend_names() {
  static const std::vector<std::string> names = {"auto", "osmesa", "egl"};
  return names;
}

GlBackend gl_backend_from_name(const std::string& name) {
  if (name == "auto") return GlBackend::Auto;
  if (name == "osmesa") return GlBackend::OsMesa;
  if (name == "egl") return GlBackend::Egl;
  throw InputError("render.backend = \"" + name + "\": expected auto, osmesa or egl");
}

std::unique_ptr<GlContext> make_headless_context(GlBackend backend) {
  if (backend == GlBackend::Auto)
    backend = EglContext::gpu_present() ? GlBackend::Egl : GlBackend::OsMesa;
  if (backend == GlBackend::Egl) return std::make_unique<EglContext>();
  return std::make_unique<OsMesaContext>();
}

}  // namespace bs::render
