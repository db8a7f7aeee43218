// The hull's vertex array and the horizontal profile the shaders keep the water out of the hull
// with, built without GL from the snapshot's body-frame SurfaceMesh.
#pragma once

#include <array>
#include <vector>

#include "render/mesh_data.hpp"
#include "scene/snapshot.hpp"

namespace bs::render {

inline constexpr int kProfile = 48;  // profile heights; must match shaders/common.glsl

// Hull triangles with normals averaged over faces within 40 degrees of each other (keeps the
// deck edge sharp, the hemisphere smooth). One vertex per triangle corner (3 per triangle, in
// the mesh's order), each position + unit normal (6 floats).
std::vector<float> hull_vertices(const SurfaceMesh& mesh);

// Largest horizontal radius of the hull at kProfile body heights, evenly spaced from zmin to zmax
// (slices of the triangles), used by the shaders to keep water out of the hull.
struct HullProfile {
  double zmin = 0, zmax = 0;
  double bound = 0;  // largest distance of a hull vertex from the body origin
  std::array<float, kProfile> r{};
};

HullProfile hull_profile(const SurfaceMesh& mesh);

}  // namespace bs::render
