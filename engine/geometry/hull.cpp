// Hull panels and the drawn hull from parameters; see hull.hpp.
#include "geometry/hull.hpp"

#include <filesystem>

#include "core/param_decl.hpp"
#include "geometry/hull_surface.hpp"
#include "geometry/mesh_io.hpp"

namespace bs::geom {

PanelMesh hemisphere_panels(double radius, double freeboard, int radial, int vertical,
                            bool equal_volume) {
  HullSurface s = make_hemisphere_hull(radius, freeboard, radial, vertical,
                                       equal_volume ? HullFit::EqualVolume : HullFit::Inscribed);
  PanelMesh m;
  m.vertices = std::move(s.vertices);
  m.faces = std::move(s.faces);
  return m;
}

namespace {
std::shared_ptr<const SurfaceMesh> fan_triangles(const PanelMesh& m) {
  auto sm = std::make_shared<SurfaceMesh>();
  sm->vertices = m.vertices;
  for (const auto& f : m.faces)
    for (size_t i = 1; i + 1 < f.size(); ++i) sm->triangles.push_back({f[0], f[i], f[i + 1]});
  return sm;
}
}  // namespace

HullPanels build_hull_panels(const Scenario& p, const std::string& source) {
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
    h.drawn = fan_triangles(h.mesh);
  } else {
    const double R = p.real("hull.radius"), fb = p.real("hull.freeboard");
    h.mesh = hemisphere_panels(R, fb, static_cast<int>(p.integer("hull.radial_sections")),
                               static_cast<int>(p.integer("hull.vertical_sections")),
                               p.text("hull.panel_fit") == "equal-volume");
    h.drawn = std::make_shared<SurfaceMesh>(
        make_hemisphere_hull(R, fb, kDrawnRadialSections, kDrawnVerticalSections).triangles());
  }
  h.props = volume_properties(h.mesh);
  return h;
}

void declare_hull_params(ParamTable& t) {
  using namespace decl;
  integer(t, "hull.radial_sections", 16, 3, 1024, "panels around the vertical axis (Sec. 4.6: 16)");
  integer(t, "hull.vertical_sections", 9, 1, 512,
          "panel bands from the keel to the equator (Sec. 4.6: 9)");
  choice(t, "hull.panel_fit", "equal-volume", {"equal-volume", "inscribed"},
         "procedural hull vertices: equal-volume (exact volume and waterplane area) or "
         "inscribed (vertices on the sphere)");
  real(t, "hull.scale", "", 1.0, 1e-9, 1e9, "mesh file: x_body = scale * x_file + offset");
  vec(t, "hull.offset", "m", {0.0, 0.0, 0.0}, -1e6, 1e6,
      "mesh file: added to the scaled coordinates (body origin = file point -offset/scale)");
}

}  // namespace bs::geom
