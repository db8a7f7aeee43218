// Declarations of the [render] parameters (renderer and capture read them; declared in core so
// that scenario files validate even in builds without the renderer).
#include "core/param_decl.hpp"

namespace bs {

void declare_render_params(ParamTable& /*t*/) {}

}  // namespace bs
