// The unit shapes the pendulum and the markers are drawn from, built without GL. Vertices are
// position + normal (6 floats); triangles are counter-clockwise seen from outside.
#pragma once

#include "render/mesh_data.hpp"

namespace bs::render {

// Unit sphere about the origin (lat-long): (slices + 1) x (stacks + 1) vertices, poles repeated.
MeshData sphere_mesh(int slices, int stacks);
// Unit cylinder: radius 1 about the z axis, z from 0 to 1, with both caps.
MeshData cylinder_mesh(int slices);

}  // namespace bs::render
