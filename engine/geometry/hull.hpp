// The hull of a scenario, built once from [hull] for every hydro model: the panels the hydro
// models integrate on (the procedural hemisphere of physics' default buoy, or a mesh file read by
// mesh_io), and the triangles the renderer draws (a finer smooth hemisphere, or the file's own
// faces). Also declares the [hull] panelling and mesh parameters (registered by
// geometry/register.cpp).
#pragma once

#include <memory>
#include <string>

#include "core/params.hpp"
#include "geometry/panels.hpp"
#include "scene/snapshot.hpp"

namespace bs::geom {

struct HullPanels {
  PanelMesh mesh;  // body frame
  VolumeProps props;
  bool from_file = false, flipped = false;
  std::string file;                          // resolved path when from a file
  std::shared_ptr<const SurfaceMesh> drawn;  // what the renderer draws (body frame)
};

// `source` is the scenario path: a relative hull.file is looked up next to it first.
HullPanels build_hull_panels(const Scenario& p, const std::string& source);

// Procedural hull with an explicit panelling.
PanelMesh hemisphere_panels(double radius, double freeboard, int radial, int vertical,
                            bool equal_volume);

// Sections of the drawn procedural hemisphere (around, keel to deck): finer than the panels so
// the hull looks round in every frame.
inline constexpr int kDrawnRadialSections = 32, kDrawnVerticalSections = 16;

// The [hull] panelling and mesh-file parameters (group "geometry").
void declare_hull_params(ParamTable& t);

}  // namespace bs::geom
