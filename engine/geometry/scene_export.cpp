// Frame meshes through assimp's exporter; see scene_export.hpp.
#include "geometry/scene_export.hpp"

#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <filesystem>
#include <memory>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace bs::geom {

namespace {

void add_cylinder(ExportMesh& m, const Vec3& a, const Vec3& b, double r, int n = 16) {
  const Vec3 axis = (b - a).normalized();
  const Vec3 u = axis.unitOrthogonal(), v = axis.cross(u);
  const int base = static_cast<int>(m.vertices.size());
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * i / n;
    const Vec3 d = r * (std::cos(t) * u + std::sin(t) * v);
    m.vertices.push_back(a + d);
    m.vertices.push_back(b + d);
  }
  const int ca = static_cast<int>(m.vertices.size()), cb = ca + 1;
  m.vertices.push_back(a);
  m.vertices.push_back(b);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const int a0 = base + 2 * i, b0 = a0 + 1, a1 = base + 2 * j, b1 = a1 + 1;
    m.triangles.push_back({a0, a1, b1});
    m.triangles.push_back({a0, b1, b0});
    m.triangles.push_back({ca, a1, a0});
    m.triangles.push_back({cb, b0, b1});
  }
}

void add_sphere(ExportMesh& m, const Vec3& c, double r, int slices = 24, int stacks = 12) {
  // One vertex at each pole, rings between.
  const int top = static_cast<int>(m.vertices.size());
  m.vertices.push_back(c + Vec3(0, 0, r));
  for (int j = 1; j < stacks; ++j) {
    const double th = kPi * j / stacks;
    for (int i = 0; i < slices; ++i) {
      const double ph = 2 * kPi * i / slices;
      m.vertices.push_back(c + r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                                        std::cos(th)));
    }
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.push_back(c - Vec3(0, 0, r));
  auto ring = [&](int j, int i) { return top + 1 + (j - 1) * slices + (i % slices); };
  for (int i = 0; i < slices; ++i) {
    m.triangles.push_back({top, ring(1, i), ring(1, i + 1)});
    m.triangles.push_back({bottom, ring(stacks - 1, i + 1), ring(stacks - 1, i)});
    for (int j = 1; j + 1 < stacks; ++j) {
      m.triangles.push_back({ring(j, i), ring(j + 1, i), ring(j + 1, i + 1)});
      m.triangles.push_back({ring(j, i), ring(j + 1, i + 1), ring(j, i + 1)});
    }
  }
}

}  // namespace

std::vector<ExportMesh> frame_meshes(const FrameSnapshot& s) {
  std::vector<ExportMesh> out;
  const double R = s.hull_radius;
  if (s.hull) {
    ExportMesh h{"hull", Vec3(0.85, 0.85, 0.82)};
    const Mat3 Rm = s.orientation.toRotationMatrix();
    for (const auto& v : s.hull->vertices) h.vertices.push_back(s.position + Rm * v);
    h.triangles = s.hull->triangles;
    out.push_back(std::move(h));
  }
  ExportMesh w{"wetted", Vec3(0.45, 0.16, 0.08)};
  for (const auto& p : s.wetted) {
    const int base = static_cast<int>(w.vertices.size());
    for (const auto& x : p.polygon) w.vertices.push_back(x);
    for (size_t i = 1; i + 1 < p.polygon.size(); ++i)
      w.triangles.push_back({base, base + static_cast<int>(i), base + static_cast<int>(i) + 1});
  }
  out.push_back(std::move(w));
  if (s.pendulum) {
    ExportMesh arm{"pendulum_arm", Vec3(0.55, 0.57, 0.6)};
    if ((s.pendulum_bob - s.pendulum_pivot).norm() > 1e-9)
      add_cylinder(arm, s.pendulum_pivot, s.pendulum_bob, 0.03 * R);
    out.push_back(std::move(arm));
    ExportMesh bob{"pendulum_bob", Vec3(0.75, 0.12, 0.08)};
    add_sphere(bob, s.pendulum_bob, 0.1 * R);
    out.push_back(std::move(bob));
  }
  ExportMesh fsm{"free_surface", Vec3(0.05, 0.25, 0.45)};
  const FreeSurfaceSnapshot& fs = s.free_surface;
  if (!fs.nodes.empty()) {
    for (size_t i = 0; i < fs.nodes.size(); ++i)
      fsm.vertices.push_back(fs.nodes[i] +
                             Vec3(0, 0, i < fs.disturbance_eta.size() ? fs.disturbance_eta[i] : 0));
    fsm.triangles = fs.triangles;
  } else {
    const double lambda = s.waves.k > 0 ? 2 * kPi / s.waves.k : 4 * R;
    const double L = std::max(4 * R, lambda);
    const int n = std::clamp(static_cast<int>(std::ceil(2 * L / (lambda / 24))), 16, 120);
    const double h = 2 * L / n;
    const Vec2 c(std::round(s.position.x() / h) * h, std::round(s.position.y() / h) * h);
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const double x = c.x() - L + i * h, y = c.y() - L + j * h;
        fsm.vertices.emplace_back(x, y, s.waves.elevation(x, y));
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = j * (n + 1) + i;
        fsm.triangles.push_back({a, a + 1, a + n + 2});
        fsm.triangles.push_back({a, a + n + 2, a + n + 1});
      }
  }
  out.push_back(std::move(fsm));
  out.erase(std::remove_if(out.begin(), out.end(), [](const ExportMesh& m) { return m.triangles.empty(); }),
            out.end());
  return out;
}

const std::vector<std::pair<std::string, std::string>>& export_formats() {
  static const std::vector<std::pair<std::string, std::string>> f = {
      {"gltf", "gltf"}, {"glb", "glb"}, {"obj", "obj"}, {"ply", "ply"}};
  return f;
}

void export_meshes(const std::vector<ExportMesh>& meshes, const std::string& path,
                   const std::string& format) {
  const char* id = format == "gltf" ? "gltf2"
                   : format == "glb" ? "glb2"
                   : format == "obj" ? "obj"
                   : format == "ply" ? "ply"
                                     : nullptr;
  if (!id) throw InputError("export format '" + format + "': expected gltf, glb, obj or ply");
  if (meshes.empty()) throw InputError(path + ": nothing to export (no meshes in the frame)");
  const bool y_up = format != "ply";
  // PLY holds one mesh: merge them.
  std::vector<ExportMesh> ms = meshes;
  if (format == "ply") {
    ExportMesh all{"buoyscope"};
    for (const auto& m : meshes) {
      const int base = static_cast<int>(all.vertices.size());
      all.vertices.insert(all.vertices.end(), m.vertices.begin(), m.vertices.end());
      for (const auto& t : m.triangles) all.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    }
    ms = {all};
  }
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode("buoyscope");
  const unsigned n = static_cast<unsigned>(ms.size());
  scene->mNumMeshes = n;
  scene->mMeshes = new aiMesh*[n];
  scene->mNumMaterials = n;
  scene->mMaterials = new aiMaterial*[n];
  scene->mRootNode->mNumChildren = n;
  scene->mRootNode->mChildren = new aiNode*[n];
  for (unsigned i = 0; i < n; ++i) {
    const ExportMesh& m = ms[i];
    auto* mesh = new aiMesh();
    scene->mMeshes[i] = mesh;
    mesh->mName = aiString(m.name);
    mesh->mMaterialIndex = i;
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mNumVertices = static_cast<unsigned>(m.vertices.size());
    mesh->mVertices = new aiVector3D[mesh->mNumVertices];
    for (unsigned k = 0; k < mesh->mNumVertices; ++k) {
      const Vec3& v = m.vertices[k];
      mesh->mVertices[k] = y_up ? aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.z()),
                                             static_cast<ai_real>(-v.y()))
                                : aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()),
                                             static_cast<ai_real>(v.z()));
    }
    mesh->mNumFaces = static_cast<unsigned>(m.triangles.size());
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      aiFace& face = mesh->mFaces[f];
      face.mNumIndices = 3;
      face.mIndices = new unsigned[3];
      for (int c = 0; c < 3; ++c) face.mIndices[c] = static_cast<unsigned>(m.triangles[f][c]);
    }
    auto* mat = new aiMaterial();
    const aiString mname(m.name + "_material");
    mat->AddProperty(&mname, AI_MATKEY_NAME);
    const aiColor4D col(static_cast<float>(m.color.x()), static_cast<float>(m.color.y()),
                        static_cast<float>(m.color.z()), 1.0f);
    mat->AddProperty(&col, 1, AI_MATKEY_COLOR_DIFFUSE);
    mat->AddProperty(&col, 1, AI_MATKEY_BASE_COLOR);
    scene->mMaterials[i] = mat;
    auto* node = new aiNode(m.name);
    node->mParent = scene->mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{i};
    scene->mRootNode->mChildren[i] = node;
  }
  // Written into a temporary folder beside the target, then renamed into place: the files
  // (the .gltf with its .bin, the .obj with its .mtl) appear only when complete.
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  const fs::path tmp = parent / (".export-" + target.filename().string() + ".tmp");
  fs::remove_all(tmp, ec);
  make_dir(tmp.string(), "a temporary folder");  // and the parent
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), id, (tmp / target.filename()).string()) != aiReturn_SUCCESS) {
    fs::remove_all(tmp, ec);
    throw InputError(path + ": assimp could not write " + format + " (" +
                     exporter.GetErrorString() + ")");
  }
  for (const auto& e : fs::directory_iterator(tmp)) {
    fs::rename(e.path(), parent / e.path().filename(), ec);
    if (ec) throw InputError((parent / e.path().filename()).string() + ": " + ec.message());
  }
  fs::remove_all(tmp, ec);
}

}  // namespace bs::geom
