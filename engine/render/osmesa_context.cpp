// OSMesa core-profile context (OSMesaCreateContextAttribs with
// OSMESA_CORE_PROFILE gives GL 4.5 on llvmpipe). Only osmesa.h is included here: it pulls in
// <GL/gl.h>, which must not meet glad's header in one translation unit.
#include <GL/osmesa.h>

#include <stdexcept>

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
  if (!ctx) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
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
    throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
}

}  // namespace bs::render
