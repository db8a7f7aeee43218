// The hull as panels in the body frame: the procedural hemisphere (physics/hull_surface) or a
// mesh file (mesh_io), from the [hull] parameters. Shared by the hydro models and commands.
#pragma once

#include <string>

#include "core/params.hpp"
#include "hydro/panels.hpp"

namespace bs::hydro {

struct HullPanels {
  PanelMesh mesh;  // body frame
  VolumeProps props;
  bool from_file = false, flipped = false;
  std::string file;  // resolved path when from a file
};

// `source` is the scenario path: a relative hull.file is looked up next to it first.
HullPanels build_hull_panels(const ParamSet& p, const std::string& source);

// Procedural hull with an explicit panelling.
PanelMesh hemisphere_panels(double radius, double freeboard, int radial, int vertical,
                            bool equal_volume);

}  // namespace bs::hydro
