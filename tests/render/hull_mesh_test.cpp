// The hull's vertex array and profile (render/hull_mesh.cpp), no GL: one vertex per triangle
// corner at the mesh's positions, unit normals, sharp at a box's 90-degree edges and smooth
// (radial) on a fine sphere; the profile's heights, bound and radii for a box and a sphere.
#include "render/hull_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace bs;
using namespace bs::render;

namespace {

// Axis-aligned box [-a, a] x [-a, a] x [z0, z1], two outward triangles per face.
SurfaceMesh box(double a, double z0, double z1) {
  SurfaceMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(Vec3(i & 1 ? a : -a, i & 2 ? a : -a, i & 4 ? z1 : z0));
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  return m;
}

// Lat-long sphere of radius r, outward triangles, poles shared.
SurfaceMesh sphere(double r, int slices, int stacks) {
  SurfaceMesh m;
  m.vertices.push_back(Vec3(0, 0, r));
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const double th = kPi * i / stacks, ph = 2 * kPi * j / slices;
      m.vertices.push_back(
          r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  m.vertices.push_back(Vec3(0, 0, -r));
  const int south = static_cast<int>(m.vertices.size()) - 1;
  auto v = [&](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) {
    m.triangles.push_back({0, v(1, j), v(1, j + 1)});
    m.triangles.push_back({south, v(stacks - 1, j + 1), v(stacks - 1, j)});
  }
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      m.triangles.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      m.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  return m;
}

Vec3 vec(const std::vector<float>& v, size_t vertex, int offset) {
  const size_t i = vertex * 6 + static_cast<size_t>(offset);
  return Vec3(v[i], v[i + 1], v[i + 2]);
}

}  // namespace

TEST(HullMesh, VerticesFollowTheTrianglesWithUnitNormals) {
  const SurfaceMesh m = sphere(0.5, 24, 12);
  const std::vector<float> v = hull_vertices(m);
  ASSERT_EQ(v.size(), m.triangles.size() * 3 * 6);
  for (size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const size_t i = 3 * t + static_cast<size_t>(k);
      EXPECT_LT((vec(v, i, 0) - m.vertices[m.triangles[t][k]]).norm(), 1e-6);
      EXPECT_NEAR(vec(v, i, 3).norm(), 1.0, 1e-6);
      // Smooth: about the sphere's radial direction (the facets' normals are 7.5 deg apart).
      EXPECT_GT(vec(v, i, 3).dot(m.vertices[m.triangles[t][k]].normalized()), 0.99);
    }
}

TEST(HullMesh, BoxEdgesStaySharp) {
  const SurfaceMesh m = box(0.3, -0.2, 0.1);
  const std::vector<float> v = hull_vertices(m);
  ASSERT_EQ(v.size(), 12u * 3u * 6u);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const Vec3 face = (m.vertices[tri[1]] - m.vertices[tri[0]])
                          .cross(m.vertices[tri[2]] - m.vertices[tri[0]])
                          .normalized();
    for (int k = 0; k < 3; ++k) {
      const Vec3 n = vec(v, 3 * t + static_cast<size_t>(k), 3);
      EXPECT_NEAR(n.norm(), 1.0, 1e-6);
      EXPECT_NEAR(n.dot(face), 1.0, 1e-6) << "triangle " << t << " corner " << k;
    }
  }
}

TEST(HullMesh, ProfileOfABox) {
  // Heights exact in binary: the profile's heights zmin + (zmax - zmin) i / 47 end exactly at
  // zmax. (Otherwise the last one may round past zmax and find no hull there: radius 0.)
  const SurfaceMesh m = box(0.3, -0.25, 0.5);
  const HullProfile p = hull_profile(m);
  EXPECT_DOUBLE_EQ(p.zmin, -0.25);
  EXPECT_DOUBLE_EQ(p.zmax, 0.5);
  EXPECT_NEAR(p.bound, std::sqrt(0.3 * 0.3 * 2 + 0.5 * 0.5), 1e-12);
  // Every height cuts the vertical edges at the corners: radius a sqrt(2).
  for (int i = 0; i < kProfile; ++i) EXPECT_NEAR(p.r[i], 0.3 * std::sqrt(2.0), 1e-6) << i;
}

TEST(HullMesh, ProfileOfASphere) {
  const double r = 0.5;
  const SurfaceMesh m = sphere(r, 64, 32);
  const HullProfile p = hull_profile(m);
  EXPECT_NEAR(p.zmin, -r, 1e-12);
  EXPECT_NEAR(p.zmax, r, 1e-12);
  EXPECT_NEAR(p.bound, r, 1e-12);
  // The slices' largest radius: at most the sphere's, at least its inscribed polygon's chord
  // (cos(pi / slices) of it, less the stacks' chord sag near the poles).
  for (int i = 0; i < kProfile; ++i) {
    const double z = -r + 2 * r * i / (kProfile - 1);
    const double exact = std::sqrt(std::max(0.0, r * r - z * z));
    EXPECT_LE(p.r[i], exact + 1e-6) << i;
    EXPECT_GE(p.r[i], exact * std::cos(kPi / 64) - 0.01) << i;
  }
}

TEST(HullMesh, EmptyMeshHasNoProfile) {
  const HullProfile p = hull_profile(SurfaceMesh{});
  for (int i = 0; i < kProfile; ++i) EXPECT_EQ(p.r[i], 0.0f);
  EXPECT_TRUE(hull_vertices(SurfaceMesh{}).empty());
}
