// Procedural hull surface: hemisphere of radius R (centre = body origin) with a vertical
// cylindrical topside of height `freeboard` and a flat deck, as outward-oriented polygons
// (quads and pole/deck triangles). Hydro models panel it; the renderer draws its triangles.
#pragma once

#include <array>
#include <vector>

#include "core/types.hpp"
#include "scene/snapshot.hpp"

namespace bs::geom {

struct HullSurface {
  std::vector<Vec3> vertices;           // body frame
  std::vector<std::vector<int>> faces;  // counter-clockwise seen from outside (outward normal)
  SurfaceMesh triangles() const;        // fan triangulation of every face
};

// How the panel vertices approximate the curved hull.
//   Inscribed:   every vertex on the sphere / cylinder (the polyhedron is slightly too small:
//                displaced volume and waterplane area short by O(h^2)).
//   EqualVolume: horizontal coordinates scaled by sqrt(2 pi / (N sin(2 pi / N))) so every ring
//                polygon has the area of its circle (exact waterplane area), and the interior
//                hemisphere rings and keel pushed out radially by one factor s so that the
//                panelled volume below the equator equals 2/3 pi R^3 exactly.
enum class HullFit { Inscribed, EqualVolume };

// radial = sections around the vertical axis, vertical = bands from the keel to the equator;
// the topside gets bands of about the same height, the deck rings of about the same width.
HullSurface make_hemisphere_hull(double radius, double freeboard, int radial, int vertical,
                                 HullFit fit = HullFit::Inscribed);

}  // namespace bs::geom
