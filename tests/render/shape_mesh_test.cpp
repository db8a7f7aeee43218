// The unit sphere and cylinder (render/shape_mesh.cpp), no GL: vertex and index counts, indices
// in range, positions on the shape, unit normals, triangles facing outward.
#include "render/shape_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace bs;
using namespace bs::render;

namespace {

Vec3 at(const MeshData& m, size_t vertex, int offset) {
  const size_t i = vertex * 6 + static_cast<size_t>(offset);
  return Vec3(m.vertices[i], m.vertices[i + 1], m.vertices[i + 2]);
}

// Each triangle's (counter-clockwise) normal against the outward direction `out` at its centroid;
// degenerate ones (the sphere's poles) are skipped. Returns how many were checked.
template <class Out>
int expect_outward(const MeshData& m, Out out) {
  int checked = 0;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const Vec3 a = at(m, m.indices[t], 0), b = at(m, m.indices[t + 1], 0),
               c = at(m, m.indices[t + 2], 0);
    const Vec3 n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    EXPECT_GT(n.dot(out((a + b + c) / 3)), 0) << "triangle " << t / 3;
    ++checked;
  }
  return checked;
}

}  // namespace

TEST(ShapeMesh, UnitSphere) {
  const int slices = 32, stacks = 16;
  const MeshData m = sphere_mesh(slices, stacks);
  const size_t nv = static_cast<size_t>((slices + 1) * (stacks + 1));
  ASSERT_EQ(m.vertices.size(), nv * 6);
  ASSERT_EQ(m.indices.size(), static_cast<size_t>(slices * stacks * 6));
  for (unsigned i : m.indices) ASSERT_LT(i, nv);
  for (size_t i = 0; i < nv; ++i) {
    EXPECT_NEAR(at(m, i, 0).norm(), 1.0, 1e-6);
    EXPECT_LT((at(m, i, 3) - at(m, i, 0)).norm(), 1e-7);  // normal = position
  }
  const int checked = expect_outward(m, [](const Vec3& c) { return c; });
  EXPECT_EQ(checked, slices * stacks * 2 - 2 * slices);  // all but the poles' slivers
}

TEST(ShapeMesh, UnitCylinderWithCaps) {
  const int slices = 24;
  const MeshData m = cylinder_mesh(slices);
  const size_t side = 2 * (slices + 1), cap = 1 + (slices + 1), nv = side + 2 * cap;
  ASSERT_EQ(m.vertices.size(), nv * 6);
  ASSERT_EQ(m.indices.size(), static_cast<size_t>(slices * 6 + 2 * slices * 3));
  for (unsigned i : m.indices) ASSERT_LT(i, nv);
  for (size_t i = 0; i < nv; ++i) {
    const Vec3 p = at(m, i, 0), n = at(m, i, 3);
    EXPECT_NEAR(n.norm(), 1.0, 1e-6);
    EXPECT_GE(p.z(), 0.0);
    EXPECT_LE(p.z(), 1.0);
    if (i < side) {  // the side: on the unit circle, normal radial
      EXPECT_NEAR(p.head<2>().norm(), 1.0, 1e-6);
      EXPECT_LT((n - Vec3(p.x(), p.y(), 0)).norm(), 1e-6);
    } else {  // the caps: normal along the axis, out of the cylinder
      EXPECT_NEAR(std::abs(n.z()), 1.0, 1e-7);
      EXPECT_EQ(n.z() > 0, p.z() == 1.0);
      EXPECT_LE(p.head<2>().norm(), 1.0 + 1e-6);
    }
  }
  const int checked = expect_outward(m, [](const Vec3& c) {
    if (c.z() < 1e-6) return Vec3(-Vec3::UnitZ());
    if (c.z() > 1 - 1e-6) return Vec3(Vec3::UnitZ());
    return Vec3(c.x(), c.y(), 0);
  });
  EXPECT_EQ(checked, slices * 4);
}
