// Tests of engine/geometry/scene_export: the meshes of a frame (names, counts, the pendulum
// parts where the snapshot puts them) and every format written through assimp and read back
// with assimp's importer (mesh names, vertex and face counts, the Y-up convention of glTF and
// OBJ, PLY's merged mesh in Z-up); an unknown format names the allowed ones.
#include "geometry/scene_export.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <map>

#include "core/error.hpp"

using namespace bs;
using namespace bs::geom;

namespace {

FrameSnapshot frame() {
  FrameSnapshot s;
  auto hull = std::make_shared<SurfaceMesh>();
  hull->vertices = {{0, 0, -0.2}, {0.2, 0, 0}, {0, 0.2, 0}, {-0.2, 0, 0}, {0, -0.2, 0}};
  hull->triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
  s.hull = hull;
  s.hull_radius = 0.2;
  s.position = Vec3(1.0, 2.0, -0.05);
  s.pendulum = true;
  s.pendulum_pivot = Vec3(1.0, 2.0, -0.1);
  s.pendulum_bob = Vec3(1.2, 2.0, -0.1);
  s.wetted.push_back({{{1, 2, -0.25}, {1.1, 2, -0.05}, {1, 2.1, -0.05}, {0.95, 2.0, -0.1}}, 2000});
  s.waves.components.push_back({0.03, 3.26, 5.65, Vec2(1, 0), 0.0});
  s.waves.k = 3.26;
  s.t = 1.5;
  return s;
}

std::string out_dir() {
  const auto d = std::filesystem::path(BUOYSCOPE_BINARY_DIR) / "test-output" / "scene_export";
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

}  // namespace

TEST(SceneExport, FrameMeshes) {
  const FrameSnapshot s = frame();
  const auto ms = frame_meshes(s);
  std::map<std::string, const ExportMesh*> by;
  for (const auto& m : ms) by[m.name] = &m;
  ASSERT_EQ(by.size(), 5u);
  EXPECT_EQ(by["hull"]->triangles.size(), 4u);
  EXPECT_NEAR((by["hull"]->vertices[0] - Vec3(1.0, 2.0, -0.25)).norm(), 0.0, 1e-15);
  EXPECT_EQ(by["wetted"]->triangles.size(), 2u);  // a quad, fan-triangulated
  // The bob sphere is centred on the bob, the arm spans pivot to bob.
  Vec3 c = Vec3::Zero();
  for (const auto& v : by["pendulum_bob"]->vertices) c += v;
  c /= static_cast<double>(by["pendulum_bob"]->vertices.size());
  EXPECT_LT((c - s.pendulum_bob).norm(), 1e-12);
  double xmin = 1e9, xmax = -1e9;
  for (const auto& v : by["pendulum_arm"]->vertices) xmin = std::min(xmin, v.x()), xmax = std::max(xmax, v.x());
  EXPECT_NEAR(xmax - xmin, 0.2, 0.01);
  // Incident-sea grid around the hull, on the wave.
  for (const auto& v : by["free_surface"]->vertices)
    ASSERT_NEAR(v.z(), s.waves.elevation(v.x(), v.y()), 1e-15);
}

TEST(SceneExport, EveryFormatReadsBackWithAssimp) {
  const auto ms = frame_meshes(frame());
  const std::string dir = out_dir();
  size_t total_v = 0, total_f = 0;
  for (const auto& m : ms) total_v += m.vertices.size(), total_f += m.triangles.size();
  for (const auto& [fmt, ext] : export_formats()) {
    SCOPED_TRACE(fmt);
    const std::string path = dir + "/frame." + ext;
    export_meshes(ms, path, fmt);
    EXPECT_FALSE(std::filesystem::exists(dir + "/.export-frame." + ext + ".tmp"));
    Assimp::Importer imp;
    const aiScene* sc = imp.ReadFile(path, 0);
    ASSERT_TRUE(sc) << imp.GetErrorString();
    size_t nv = 0, nf = 0;
    std::map<std::string, const aiMesh*> names;
    for (unsigned i = 0; i < sc->mNumMeshes; ++i) {
      nv += sc->mMeshes[i]->mNumVertices;
      nf += sc->mMeshes[i]->mNumFaces;
      names[sc->mMeshes[i]->mName.C_Str()] = sc->mMeshes[i];
    }
    EXPECT_EQ(nf, total_f);
    if (fmt == "ply") {
      EXPECT_EQ(sc->mNumMeshes, 1u);
      // Z-up as written: the hull's lowest vertex z = -0.25.
      float zmin = 1e9f;
      for (unsigned k = 0; k < sc->mMeshes[0]->mNumVertices; ++k)
        zmin = std::min(zmin, sc->mMeshes[0]->mVertices[k].z);
      EXPECT_NEAR(zmin, -0.25, 1e-6);
      continue;
    }
    // assimp's OBJ importer gives every face corner a vertex of its own.
    EXPECT_EQ(nv, fmt == "obj" ? 3 * total_f : total_v);
    // OBJ groups keep the names; glTF has them on meshes.
    if (fmt != "obj") {
      ASSERT_TRUE(names.count("hull"));
      // Y-up: the hull's first vertex (1, 2, -0.25) is stored as (1, -0.25, -2).
      const aiVector3D v = names["hull"]->mVertices[0];
      EXPECT_NEAR(v.x, 1.0, 1e-6);
      EXPECT_NEAR(v.y, -0.25, 1e-6);
      EXPECT_NEAR(v.z, -2.0, 1e-6);
    }
  }
  EXPECT_THROW(export_meshes(ms, dir + "/x.fbx", "fbx"), InputError);
}
