// Mesh files through assimp, checks and writers; see mesh_io.hpp.
#include "geometry/mesh_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/process.hpp"

namespace bs::geom {

namespace {

// What assimp read: vertices of all meshes concatenated, polygon faces indexing them.
struct RawMesh {
  std::vector<Vec3> vertices;
  std::vector<std::vector<int>> faces;
};

// Parse with assimp (in the child process of read_raw); InputError with assimp's message.
RawMesh parse_with_assimp(const std::string& path) {
  Assimp::Importer imp;
  imp.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* sc =
      imp.ReadFile(path, aiProcess_PreTransformVertices | aiProcess_JoinIdenticalVertices |
                             aiProcess_SortByPType);
  if (!sc || !sc->mRootNode)
    throw InputError(path + ": cannot read the mesh: " + imp.GetErrorString());
  RawMesh r;
  for (unsigned mi = 0; mi < sc->mNumMeshes; ++mi) {
    const aiMesh* am = sc->mMeshes[mi];
    const int base = static_cast<int>(r.vertices.size());
    for (unsigned i = 0; i < am->mNumVertices; ++i)
      r.vertices.push_back(Vec3(am->mVertices[i].x, am->mVertices[i].y, am->mVertices[i].z));
    for (unsigned fi = 0; fi < am->mNumFaces; ++fi) {
      const aiFace& f = am->mFaces[fi];
      if (f.mNumIndices < 3) continue;
      std::vector<int> ids;
      for (unsigned k = 0; k < f.mNumIndices; ++k) {
        if (f.mIndices[k] >= am->mNumVertices)
          throw InputError(path + ": a face refers to a vertex that does not exist");
        ids.push_back(base + static_cast<int>(f.mIndices[k]));
      }
      r.faces.push_back(std::move(ids));
    }
  }
  return r;
}

void put_bytes(std::string& b, const void* p, size_t n) {
  b.append(static_cast<const char*>(p), n);
}

// The child's answer: u8 ok, then the mesh (u64 vertex count, xyz doubles, u64 face count, each
// u32 n + n i32) or the error message.
std::string encode(const RawMesh& m) {
  std::string b(1, '\1');
  const std::uint64_t nv = m.vertices.size(), nf = m.faces.size();
  put_bytes(b, &nv, 8);
  for (const auto& v : m.vertices) put_bytes(b, v.data(), 24);
  put_bytes(b, &nf, 8);
  for (const auto& f : m.faces) {
    const auto n = static_cast<std::uint32_t>(f.size());
    put_bytes(b, &n, 4);
    put_bytes(b, f.data(), 4 * f.size());
  }
  return b;
}

RawMesh decode(const std::string& b, const std::string& path) {
  size_t at = 1;
  auto get = [&](void* p, size_t n) {
    if (at + n > b.size()) throw InputError(path + ": the mesh reader returned a short answer");
    std::memcpy(p, b.data() + at, n);
    at += n;
  };
  RawMesh m;
  std::uint64_t nv = 0, nf = 0;
  get(&nv, 8);
  if (nv > b.size() / 24) throw InputError(path + ": the mesh reader returned a bad answer");
  m.vertices.resize(nv);
  for (auto& v : m.vertices) get(v.data(), 24);
  get(&nf, 8);
  if (nf > b.size() / 4) throw InputError(path + ": the mesh reader returned a bad answer");
  m.faces.resize(nf);
  for (auto& f : m.faces) {
    std::uint32_t n = 0;
    get(&n, 4);
    if (n > b.size() / 4) throw InputError(path + ": the mesh reader returned a bad answer");
    f.resize(n);
    get(f.data(), 4 * static_cast<size_t>(n));
  }
  return m;
}

// assimp 5.2 hangs or crashes on some malformed files (tests/fuzz found a PLY header without
// end_header that loops for ever): the file is parsed in a child process with limits on CPU
// time and memory; the parent reads its answer through a pipe. A reader that fails, crashes or
// runs out of time is an InputError naming the file, never a crash or a hang of the program.
int g_cpu_seconds = 20;

RawMesh read_raw(const std::string& path) {
  const int kCpuSeconds = g_cpu_seconds, kWallSeconds = 2 * g_cpu_seconds;
  auto reader = [&](int out) {
    // The parent's handlers (crash reporters, Ctrl-C flags) are not the child's.
    for (int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL, SIGINT, SIGTERM, SIGALRM, SIGXCPU})
      signal(sig, SIG_DFL);
    const rlimit cpu{static_cast<rlim_t>(kCpuSeconds), static_cast<rlim_t>(kCpuSeconds + 1)};
    setrlimit(RLIMIT_CPU, &cpu);
    std::string answer;
    try {
      answer = encode(parse_with_assimp(path));
    } catch (const std::exception& e) {
      answer = std::string(1, '\0') + e.what();
    }
    for (size_t done = 0; done < answer.size();) {
      const ssize_t n = write(out, answer.data() + done, answer.size() - done);
      if (n <= 0) return kExitFailure;  // the parent stopped reading
      done += static_cast<size_t>(n);
    }
    return kExitOk;
  };
  Child child;
  try {
    child = fork_call(reader);
  } catch (const SpawnError& e) {
    throw InputError(path + ": cannot start the mesh reader (fork: " + e.cause() + ")");
  } catch (const std::system_error&) {
    throw InputError(path + ": cannot start the mesh reader (pipe)");
  }
  const auto t0 = std::chrono::steady_clock::now();
  bool timed_out = false;
  while (!child.read_output(500)) {
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(kWallSeconds)) {
      timed_out = true;
      child.kill(SIGKILL);
      break;
    }
  }
  const ExitStatus status = child.wait();
  const std::string& answer = child.output();
  const std::string bad = path + ": the mesh reader (assimp) ";
  if (timed_out || status.signal == SIGXCPU)
    throw InputError(bad + "did not finish within " +
                     std::to_string(timed_out ? kWallSeconds : kCpuSeconds) +
                     " s: the file is malformed or far too large");
  if (status.signaled())
    throw InputError(bad + "crashed on this file (" + strsignal(status.signal) +
                     "): it is malformed or not a mesh file");
  if (!status.ok() || answer.empty()) throw InputError(bad + "failed on this file");
  if (answer[0] == '\0') throw InputError(answer.substr(1));
  return decode(answer, path);
}

// Fast checks of the parts of a file assimp 5.2 does not check before it loops (tests/fuzz):
// a PLY header must end with end_header.
void precheck(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string head(65536, '\0');
  f.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(f.gcount()));
  if (head.compare(0, 3, "ply") == 0 && (head.size() < 4 || head[3] == '\n' || head[3] == '\r')) {
    const auto end = head.find("end_header");
    if (end == std::string::npos)
      throw InputError(path + ": not a valid PLY file (no end_header line in the header)");
    const auto format = head.find("\nformat ");
    if (format == std::string::npos || format > end)
      throw InputError(path + ": not a valid PLY file (no format line in the header)");
  }
}

}  // namespace

void set_mesh_reader_limit(int cpu_seconds) {
  g_cpu_seconds = std::max(1, cpu_seconds);
}

PanelMesh read_mesh(const std::string& path, double scale, const Vec3& offset) {
  {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw InputError(path + (std::filesystem::exists(path, ec)
                                   ? ": not a regular file (a mesh file is needed)"
                                   : ": cannot open the mesh file (no such file)"));
    std::ifstream f(path);
    if (!f) throw InputError(path + ": cannot open the mesh file");
  }
  precheck(path);
  RawMesh rm = read_raw(path);
  std::vector<Vec3>& raw = rm.vertices;
  std::vector<std::vector<int>>& faces = rm.faces;
  for (const auto& v : raw)
    if (!v.allFinite()) throw InputError(path + ": the mesh has non-finite vertex coordinates");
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
    // The split mesh is what the panels use: it must pass the same checks (a face warped so far
    // that its fan of triangles folds over does not).
    const MeshCheck again = check_mesh(r.mesh);
    if (!again.ok() || again.inward) {
      std::ostringstream s;
      s << path << ": unusable hull mesh: after splitting " << r.split_faces
        << " warped faces into triangles";
      for (const auto& e : again.errors) s << "\n  - " << e;
      if (again.ok()) s << "\n  - the triangles face inward (faces warped too far to split)";
      throw InputError(s.str());
    }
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
