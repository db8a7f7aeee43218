// Unit sphere and cylinder vertex arrays (see shape_mesh.hpp).
#include "render/shape_mesh.hpp"

#include <cmath>

namespace bs::render {

MeshData sphere_mesh(int slices, int stacks) {
  MeshData m;
  std::vector<float>& v = m.vertices;
  std::vector<unsigned>& idx = m.indices;
  for (int i = 0; i <= stacks; ++i) {
    const double th = kPi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double ph = 2 * kPi * j / slices;
      const Vec3 n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      push(v, n);
      push(v, n);
    }
  }
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const unsigned a = static_cast<unsigned>(i * (slices + 1) + j), b = a + slices + 1;
      idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return m;
}

MeshData cylinder_mesh(int slices) {
  MeshData m;
  std::vector<float>& v = m.vertices;
  std::vector<unsigned>& idx = m.indices;
  for (int j = 0; j <= slices; ++j) {
    const double ph = 2 * kPi * j / slices;
    const Vec3 n(std::cos(ph), std::sin(ph), 0);
    push(v, Vec3(n.x(), n.y(), 0));
    push(v, n);
    push(v, Vec3(n.x(), n.y(), 1));
    push(v, n);
  }
  for (int j = 0; j < slices; ++j) {
    const unsigned a = static_cast<unsigned>(2 * j);
    idx.insert(idx.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  for (int cap = 0; cap < 2; ++cap) {
    const double z = cap;
    const Vec3 n(0, 0, cap ? 1 : -1);
    const unsigned c = static_cast<unsigned>(v.size() / 6);
    push(v, Vec3(0, 0, z));
    push(v, n);
    for (int j = 0; j <= slices; ++j) {
      const double ph = 2 * kPi * j / slices;
      push(v, Vec3(std::cos(ph), std::sin(ph), z));
      push(v, n);
    }
    for (int j = 0; j < slices; ++j) {
      const unsigned a = c + 1 + static_cast<unsigned>(j);
      if (cap)
        idx.insert(idx.end(), {c, a, a + 1});
      else
        idx.insert(idx.end(), {c, a + 1, a});
    }
  }
  return m;
}

}  // namespace bs::render
