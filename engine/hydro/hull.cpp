// Hull panels from parameters; see hull.hpp.
#include "hydro/hull.hpp"

#include <filesystem>

#include "hydro/mesh_io.hpp"
#include "physics/hull_surface.hpp"

namespace bs::hydro {

PanelMesh hemisphere_panels(double radius, double freeboard, int radial, int vertical,
                            bool equal_volume) {
  HullSurface s = make_hemisphere_hull(radius, freeboard, radial, vertical,
                                       equal_volume ? HullFit::EqualVolume : HullFit::Inscribed);
  PanelMesh m;
  m.vertices = std::move(s.vertices);
  m.faces = std::move(s.faces);
  return m;
}

HullPanels build_hull_panels(const ParamSet& p, const std::string& source) {
  HullPanels h;
  if (p.text("hull.shape") == "mesh") {
    namespace fs = std::filesystem;
    std::string file = p.text("hull.file");
    fs::path f(file);
    if (f.is_relative() && !source.empty()) {
      fs::path beside = fs::path(source).parent_path() / f;
      if (fs::exists(beside)) f = beside;
    }
    const auto& o = p.vec("hull.offset");
    LoadedMesh lm = load_hull_mesh(f.string(), p.real("hull.scale"), Vec3(o[0], o[1], o[2]));
    h.mesh = std::move(lm.mesh);
    h.flipped = lm.flipped;
    h.from_file = true;
    h.file = f.string();
  } else {
    h.mesh = hemisphere_panels(p.real("hull.radius"), p.real("hull.freeboard"),
                               static_cast<int>(p.integer("hull.radial_sections")),
                               static_cast<int>(p.integer("hull.vertical_sections")),
                               p.text("hull.panel_fit") == "equal-volume");
  }
  h.props = volume_properties(h.mesh);
  return h;
}

}  // namespace bs::hydro
