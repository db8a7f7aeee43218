// Rendering part of the `buoyscope` module (frames to PNG / numpy, cameras, MP4). Built from
// render_bindings.cpp when the renderer is available; otherwise render_bindings_none.cpp sets
// buoyscope.can_render = False and rendering calls are absent.
#pragma once

#include <pybind11/pybind11.h>

namespace bs::script {
void bind_render(pybind11::module_& m);
}
