// Vertex arrays built on the CPU, without GL: interleaved float attributes and triangle (or
// segment) indices, as render/gl_util.hpp's Mesh uploads them.
#pragma once

#include <vector>

#include "core/types.hpp"

namespace bs::render {

struct MeshData {
  std::vector<float> vertices;    // interleaved attributes (the layout is the builder's)
  std::vector<unsigned> indices;  // into the vertices; empty: draw the vertices in order
};

// Appends a vector's three coordinates as floats.
inline void push(std::vector<float>& v, const Vec3& a) {
  v.push_back(static_cast<float>(a.x()));
  v.push_back(static_cast<float>(a.y()));
  v.push_back(static_cast<float>(a.z()));
}

}  // namespace bs::render
