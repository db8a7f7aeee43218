// Golden image of a hull loaded from a mesh file (tests/golden/meshes/spar.obj read with assimp,
// the library the hull loader uses): the same comparison as `buoyscope golden check`, baseline
// tests/golden/mesh-hull.png, failure images in captures/test-output/mesh-hull/.
// BUOYSCOPE_GOLDEN_UPDATE=1 rewrites the baseline (look at it before committing).
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <cstdlib>

#include "capture/image_compare.hpp"
#include "capture/png_io.hpp"
#include "render/renderer.hpp"

using namespace bs;

namespace {
SurfaceMesh load_obj(const std::string& path) {
  Assimp::Importer imp;
  const aiScene* sc = imp.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!sc || sc->mNumMeshes != 1) throw std::runtime_error("cannot read " + path);
  const aiMesh* m = sc->mMeshes[0];
  SurfaceMesh out;
  for (unsigned i = 0; i < m->mNumVertices; ++i)
    out.vertices.emplace_back(m->mVertices[i].x, m->mVertices[i].y, m->mVertices[i].z);
  for (unsigned f = 0; f < m->mNumFaces; ++f)
    out.triangles.push_back({static_cast<int>(m->mFaces[f].mIndices[0]),
                             static_cast<int>(m->mFaces[f].mIndices[1]),
                             static_cast<int>(m->mFaces[f].mIndices[2])});
  return out;
}
}  // namespace

TEST(GoldenMesh, SparHullFromObjFile) {
  const std::string dir = std::string(BUOYSCOPE_SOURCE_DIR) + "/tests/golden";
  auto hull = std::make_shared<SurfaceMesh>(load_obj(dir + "/meshes/spar.obj"));
  ASSERT_EQ(hull->triangles.size(), 128u);  // 32 side quads as two triangles + deck + keel
  FrameSnapshot s;
  s.t = 4.0;
  s.hull = hull;
  s.hull_radius = 0.22;
  s.position = Vec3(0, 0, -0.01);
  s.orientation = Quat(Eigen::AngleAxisd(0.15, Vec3::UnitY()));
  const Mat3 R = s.orientation.toRotationMatrix();
  s.pendulum = true;
  s.pendulum_mass = 1.0;
  s.pendulum_pivot = s.position + R * Vec3(0, 0, -0.1);
  s.pendulum_bob = s.position + R * Vec3(0.15 * std::cos(0.9), 0.15 * std::sin(0.9), -0.1);
  s.pendulum_axis = R * Vec3::UnitZ();
  s.waves.amplitude = 0.03;
  s.waves.omega = 2 * kPi * 0.9;
  s.waves.k = s.waves.omega * s.waves.omega / 9.81;
  s.waves.t = s.t;
  s.waves.components = {{s.waves.amplitude, s.waves.k, s.waves.omega, s.waves.direction, 0.0}};
  s.wave_amplitude = 0.03;
  render::RenderOptions o;
  o.width = 480;
  o.height = 270;
  o.hud = false;
  o.camera = render::camera_preset("three-quarter", 0.22);
  render::FrameRenderer fr;
  const render::Image img = fr.render(s, o);
  const std::string baseline = dir + "/mesh-hull.png";
  const char* update = std::getenv("BUOYSCOPE_GOLDEN_UPDATE");
  if (update && std::string(update) == "1") capture::write_png(baseline, img);
  const auto r = capture::compare_and_report(
      img, baseline, std::string(BUOYSCOPE_SOURCE_DIR) + "/captures/test-output/mesh-hull");
  EXPECT_TRUE(r.passed) << r.summary();
}
