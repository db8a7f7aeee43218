// RenderOptions from a scenario's [render] parameters and the hull styles' names (GL-free).
#include <string>

#include "core/error.hpp"
#include "render/renderer.hpp"

namespace bs::render {

HullStyle hull_style_from_name(const std::string& name) {
  for (HullStyle s : {HullStyle::Cutaway, HullStyle::Transparent, HullStyle::Opaque})
    if (name == hull_style_name(s)) return s;
  throw InputError("hull style \"" + name + "\": expected cutaway, transparent or opaque");
}

const char* hull_style_name(HullStyle style) {
  switch (style) {
    case HullStyle::Cutaway:
      return "cutaway";
    case HullStyle::Transparent:
      return "transparent";
    case HullStyle::Opaque:
      break;
  }
  return "opaque";
}

RenderOptions RenderOptions::from_params(const Scenario& p, double hull_radius) {
  RenderOptions o;
  o.backend = gl_backend_from_name(p.text("render.backend"));
  o.width = static_cast<int>(p.integer("render.width"));
  o.height = static_cast<int>(p.integer("render.height"));
  o.msaa = static_cast<int>(p.integer("render.msaa"));
  o.fxaa = p.flag("render.fxaa");
  o.hud = p.flag("render.hud");
  o.hull_style = hull_style_from_name(p.text("render.hull_style"));
  o.wireframe = p.flag("render.wireframe");
  o.surface_half_width = p.real("render.surface_half_width");
  o.surface_cells = static_cast<int>(p.integer("render.surface_cells"));
  o.camera = camera_from_params(p, hull_radius);
  return o;
}

}  // namespace bs::render
