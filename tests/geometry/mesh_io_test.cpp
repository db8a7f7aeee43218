// Hull meshes through assimp: OBJ and STL of the procedural hull give the same volume and loads
// as the procedural panels; broken meshes are rejected naming the problem and the faces.
#include "geometry/mesh_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "geometry/hull.hpp"
#include "hydro/froude_krylov.hpp"
#include "hydro/util.hpp"
#include "physics/model.hpp"

using namespace bs;
using namespace bs::hydro;
namespace fs = std::filesystem;

namespace {
fs::path tmpdir() {
  fs::path d = fs::path(BUOYSCOPE_BINARY_DIR) / "test-output" / "hydro_mesh";
  fs::create_directories(d);
  return d;
}
Vec6 loads(const geom::PanelMesh& m) {
  WaveSpec ws;
  ws.frequency_hz = 0.8;
  ws.amplitude = 0.04;
  ws.ramp_periods = 0;
  Waves waves(ws);
  Mat3 R = quat_from_euler(0.1, -0.2, 0.3).toRotationMatrix();
  Vec3 X(0.05, -0.02, 0.01);
  WetSurface w = test::wet_surface(m, R, X, WaveLevel(waves, 0.7));
  return incident_pressure_loads(w, waves, 0.7, X, IncidentPressureOptions{}).total();
}
std::string error_of(const std::string& path) {
  try {
    geom::load_hull_mesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(MeshIo, ObjAndStlMatchProceduralHull) {
  geom::PanelMesh h = geom::hemisphere_panels(0.25, 0.1, 16, 9, true);
  const Vec6 ref = loads(h);
  const double vref = geom::volume_properties(h).volume;
  fs::path d = tmpdir();
  geom::write_obj(h, (d / "hull.obj").string());
  geom::write_stl(h, (d / "hull.stl").string());
  for (const char* name : {"hull.obj", "hull.stl"}) {
    geom::LoadedMesh m = geom::load_hull_mesh((d / name).string());
    EXPECT_FALSE(m.flipped);
    EXPECT_EQ(m.mesh.vertices.size(), h.vertices.size()) << name;
    EXPECT_NEAR(geom::volume_properties(m.mesh).volume, vref, 1e-6 * vref) << name;
    Vec6 f = loads(m.mesh);
    EXPECT_LT((f - ref).norm(), 1e-5 * ref.norm()) << name << ": " << f.transpose();
  }
  // Scale and offset: a hull drawn in millimetres with its origin at the keel.
  geom::PanelMesh mm = h;
  for (auto& v : mm.vertices) v = 1000.0 * (v + Vec3(0, 0, 0.25));
  geom::write_obj(mm, (d / "hull_mm.obj").string());
  geom::LoadedMesh m = geom::load_hull_mesh((d / "hull_mm.obj").string(), 1e-3, Vec3(0, 0, -0.25));
  EXPECT_LT((loads(m.mesh) - ref).norm(), 1e-5 * ref.norm());
  // An inward-oriented but otherwise good mesh is flipped and reported.
  geom::PanelMesh inward = h;
  geom::flip_faces(inward);
  geom::write_obj(inward, (d / "inward.obj").string());
  geom::LoadedMesh mi = geom::load_hull_mesh((d / "inward.obj").string());
  EXPECT_TRUE(mi.flipped);
  EXPECT_NEAR(geom::volume_properties(mi.mesh).volume, vref, 1e-6 * vref);
}

TEST(MeshIo, NonPlanarFacesAreSplitAndLargePolygonsWork) {
  fs::path d = tmpdir();
  // A cube whose top quad is warped (one corner raised) and whose bottom is one 80-gon fan-free
  // polygon: a prism over a regular 80-gon.
  const int n = 80;
  geom::PanelMesh m;
  for (int i = 0; i < n; ++i) {
    double a = 2 * kPi * i / n;
    m.vertices.push_back(Vec3(std::cos(a), std::sin(a), -1));
  }
  for (int i = 0; i < n; ++i) {
    double a = 2 * kPi * i / n;
    m.vertices.push_back(Vec3(std::cos(a), std::sin(a), i == 0 ? 0.05 : 0.0));
  }
  std::vector<int> bottom, top;
  for (int i = 0; i < n; ++i) {
    bottom.push_back(n - 1 - i);
    top.push_back(n + i);
  }
  m.faces.push_back(bottom);
  m.faces.push_back(top);
  for (int i = 0; i < n; ++i) m.faces.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  geom::write_obj(m, (d / "prism.obj").string());
  geom::LoadedMesh lm = geom::load_hull_mesh((d / "prism.obj").string());
  EXPECT_GE(lm.split_faces, 1);  // the warped top and the two warped side quads
  EXPECT_LT(geom::check_mesh(lm.mesh).max_nonplanarity, 1e-9);
  // Hydrostatic force of the submerged prism = rho g V (divergence theorem, exact).
  const double V = geom::volume_properties(lm.mesh).volume;
  WetSurface w = test::wet_surface(lm.mesh, Mat3::Identity(), Vec3(0, 0, -3), PlaneLevel());
  PressureLoads L = incident_pressure_loads(w, Waves(), 0, Vec3::Zero(), IncidentPressureOptions{});
  EXPECT_NEAR(L.hydrostatic(2), 1000 * 9.81 * V, 1e-9 * 1000 * 9.81 * V);
}

TEST(MeshIo, BrokenMeshesAreRejected) {
  fs::path d = tmpdir();
  geom::PanelMesh h = geom::hemisphere_panels(0.25, 0.1, 16, 9, true);
  geom::PanelMesh open = h;
  open.faces.erase(open.faces.begin() + 40);
  geom::write_obj(open, (d / "open.obj").string());
  std::string e = error_of((d / "open.obj").string());
  EXPECT_NE(e.find("not closed"), std::string::npos) << e;
  EXPECT_NE(e.find("open.obj"), std::string::npos) << e;

  geom::PanelMesh bad = h;
  std::reverse(bad.faces[7].begin(), bad.faces[7].end());
  geom::write_obj(bad, (d / "flipped_face.obj").string());
  e = error_of((d / "flipped_face.obj").string());
  EXPECT_NE(e.find("inconsistently oriented"), std::string::npos) << e;
  EXPECT_NE(e.find("7"), std::string::npos) << e;

  std::ofstream(d / "degenerate.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 2 0 0\n"
                                         "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\nf 1 2 5\n";
  e = error_of((d / "degenerate.obj").string());
  EXPECT_NE(e.find("degenerate"), std::string::npos) << e;

  std::ofstream(d / "garbage.stl") << "this is not a mesh\n";
  EXPECT_NE(error_of((d / "garbage.stl").string()), "");
  e = error_of((d / "missing.obj").string());
  EXPECT_NE(e.find("cannot open"), std::string::npos) << e;
}
