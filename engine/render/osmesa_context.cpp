// OSMesa core-profile context (OSMesaCreateContextAttribs with
// OSMESA_CORE_PROFILE gives GL 4.5 on llvmpipe). Only osmesa.h is included here: it pulls in
// <GL/gl.h>, which must not meet glad's header in one translation unit.
#include <GL/osmesa.h>

#include "core/error.hpp"
#include "render/gl_context.hpp"

namespace bs::render {

namespace {
constexpr int kContextBufferSide = 16;  // side of the context's own (unused) colour buffer
}

OsMesaContext::OsMesaContext() {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  // No context is the machine's OpenGL, not a bug: an environment error (exit 2, core/error.hpp).
  if (!ctx)
    throw InputError(
        "OSMesa: cannot create an OpenGL 3.3 core context (headless rendering needs Mesa's "
        "OSMesa with a 3.3 core driver such as llvmpipe: libosmesa6)");
  ctx_ = ctx;
  buffer_.reset(new unsigned char[kContextBufferSide * kContextBufferSide * 4]);
  make_current();
  description_ = "OSMesa " + load_gl(reinterpret_cast<GlGetProc>(&OSMesaGetProcAddress));
}

OsMesaContext::~OsMesaContext() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

void OsMesaContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), buffer_.get(), GL_UNSIGNED_BYTE,
                         kContextBufferSide, kContextBufferSide))
    throw InputError("OSMesa: OSMesaMakeCurrent failed");
}

}  // namespace bs::render
