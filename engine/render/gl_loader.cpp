// glad loading from whatever context is current (OSMesa or GLFW).
#include <glad/gl.h>

#include <string>

#include "core/error.hpp"
#include "render/gl_context.hpp"

namespace bs::render {

std::string load_gl(GlGetProc get_proc) {
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(get_proc));
  // A context without OpenGL 3.3 core is the machine's, not a bug: an environment error (exit 2).
  if (version == 0) throw InputError("OpenGL: cannot load the GL entry points");
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33)
    throw InputError("OpenGL 3.3 core is required, the context offers " +
                     std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                     std::to_string(GLAD_VERSION_MINOR(version)));
  const auto* ver = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* ren = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(ver ? ver : "?") + " / " + (ren ? ren : "?");
}

}  // namespace bs::render
