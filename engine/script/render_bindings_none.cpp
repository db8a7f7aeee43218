// Build without the renderer (BUOYSCOPE_BUILD_RENDER=OFF): the module says it cannot render.
#include "script/bindings.hpp"

namespace bs::script {
void bind_render(pybind11::module_& m) {
  m.attr("can_render") = false;
}
}  // namespace bs::script
