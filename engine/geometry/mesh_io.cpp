// Mesh files through assimp, checks and writers; see mesh_io.hpp.
#include "geometry/mesh_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.hpp"

namespace bs::geom {

PanelMesh read_mesh(const std::string& path, double scale, const Vec3& offset) {
  {
    std::ifstream f(path);
    if (!f) throw InputError(path + ": cannot open the mesh file");
  }
  Assimp::Importer imp;
  imp.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* sc =
      imp.ReadFile(path, aiProcess_PreTransformVertices | aiProcess_JoinIdenticalVertices |
                             aiProcess_SortByPType);
  if (!sc || !sc->mRootNode)
    throw InputError(path + ": cannot read the mesh: " + imp.GetErrorString());
  std::vector<Vec3> raw;
  std::vector<std::vector<int>> faces;
  for (unsigned mi = 0; mi < sc->mNumMeshes; ++mi) {
    const aiMesh* am = sc->mMeshes[mi];
    const int base = static_cast<int>(raw.size());
    for (unsigned i = 0; i < am->mNumVertices; ++i)
      raw.push_back(Vec3(am->mVertices[i].x, am->mVertices[i].y, am->mVertices[i].z));
    for (unsigned fi = 0; fi < am->mNumFaces; ++fi) {
      const aiFace& f = am->mFaces[fi];
      if (f.mNumIndices < 3) continue;
      std::vector<int> ids;
      for (unsigned k = 0; k < f.mNumIndices; ++k)
        ids.push_back(base + static_cast<int>(f.mIndices[k]));
      faces.push_back(std::move(ids));
    }
  }
  if (faces.empty()) throw InputError(path + ": the file contains no polygon faces");
  // Weld coincident vertices (across meshes, and STL's per-face copies).
  Vec3 lo = raw[0], hi = raw[0];
  for (const auto& v : raw) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double tol = 1e-7 * std::max((hi - lo).norm(), 1e-300);
  std::map<std::array<long long, 3>, int> grid;
  std::vector<int> remap(raw.size());
  PanelMesh m;
  for (size_t i = 0; i < raw.size(); ++i) {
    std::array<long long, 3> key;
    for (int a = 0; a < 3; ++a) key[a] = std::llround((raw[i][a] - lo[a]) / tol);
    int found = -1;
    // Look in the 27 neighbouring cells so that values straddling a cell edge still weld.
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it != grid.end() && (m.vertices[it->second] - raw[i]).norm() <= tol)
            found = it->second;
        }
    if (found < 0) {
      found = static_cast<int>(m.vertices.size());
      m.vertices.push_back(raw[i]);
      grid[key] = found;
    }
    remap[i] = found;
  }
  for (auto& f : faces) {
    for (int& id : f) id = remap[id];
    m.faces.push_back(f);
  }
  for (auto& v : m.vertices) v = scale * v + offset;
  return m;
}

LoadedMesh load_hull_mesh(const std::string& path, double scale, const Vec3& offset) {
  LoadedMesh r;
  r.mesh = read_mesh(path, scale, offset);
  r.check = check_mesh(r.mesh);
  if (!r.check.ok()) {
    std::ostringstream s;
    s << path << ": unusable hull mesh (" << r.mesh.faces.size() << " faces, face numbers from 0):";
    for (const auto& e : r.check.errors) s << "\n  - " << e;
    throw InputError(s.str());
  }
  if (r.check.inward) {
    flip_faces(r.mesh);
    r.flipped = true;
  }
  if (r.check.max_nonplanarity > 1e-6) {
    std::vector<std::vector<int>> faces;
    for (const auto& f : r.mesh.faces) {
      std::vector<Vec3> poly;
      for (int id : f) poly.push_back(r.mesh.vertices[id]);
      PanelGeom g = polygon_geometry(poly);
      if (f.size() > 3 && polygon_nonplanarity(poly, g) > 1e-6 * g.diameter) {
        for (size_t i = 1; i + 1 < f.size(); ++i) faces.push_back({f[0], f[i], f[i + 1]});
        ++r.split_faces;
      } else {
        faces.push_back(f);
      }
    }
    r.mesh.faces = std::move(faces);
  }
  return r;
}

void write_obj(const PanelMesh& m, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw InputError(path + ": cannot write the mesh file");
  f.precision(17);
  f << "# buoyscope hull mesh\n";
  for (const auto& v : m.vertices) f << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& fc : m.faces) {
    f << "f";
    for (int id : fc) f << " " << id + 1;
    f << "\n";
  }
}

void write_stl(const PanelMesh& m, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw InputError(path + ": cannot write the mesh file");
  f.precision(9);
  f << "solid buoyscope\n";
  for (const auto& fc : m.faces)
    for (size_t i = 1; i + 1 < fc.size(); ++i) {
      const Vec3 &a = m.vertices[fc[0]], &b = m.vertices[fc[i]], &c = m.vertices[fc[i + 1]];
      Vec3 n = (b - a).cross(c - a).normalized();
      f << " facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n  outer loop\n";
      for (const Vec3* p : {&a, &b, &c})
        f << "   vertex " << p->x() << " " << p->y() << " " << p->z() << "\n";
      f << "  endloop\n endfacet\n";
    }
  f << "endsolid buoyscope\n";
}

}  // namespace bs::geom
