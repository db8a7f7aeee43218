// Hull meshes from files (STL, OBJ, PLY, glTF and anything else assimp 5 reads): scene flattened
// with node transforms, vertices welded across meshes, points/lines dropped, then
// x_body = scale * x_file + offset. load_hull_mesh() also checks the mesh (closed, consistently
// oriented, no degenerate faces) and throws InputError naming the file and the faces; a closed
// mesh with every face inward is flipped, non-planar faces (out of plane by more than 1e-6 of
// their diameter) are split into triangles (both reported). Writers for OBJ and ASCII STL.
// Checked against: round trips of the procedural hull and broken meshes (tests/geometry).
#pragma once

#include <string>

#include "geometry/panels.hpp"

namespace bs::geom {

struct LoadedMesh {
  PanelMesh mesh;
  MeshCheck check;
  bool flipped = false;  // faces were inward and have been reversed
  int split_faces = 0;   // non-planar faces split into triangles (flat panels need planar faces)
  int source_meshes = 0;
};

// Reads and transforms; does not check. assimp parses the file in a child process with a limit
// of 20 s CPU time (40 s wall): a file it crashes or hangs on is an InputError naming the file.
PanelMesh read_mesh(const std::string& path, double scale = 1.0, const Vec3& offset = Vec3::Zero());
// Reads, transforms and checks; throws InputError for unusable meshes.
LoadedMesh load_hull_mesh(const std::string& path, double scale = 1.0,
                          const Vec3& offset = Vec3::Zero());

// The mesh reader's CPU-time limit in seconds (tests and fuzzing lower it).
void set_mesh_reader_limit(int cpu_seconds);

void write_obj(const PanelMesh& m, const std::string& path);
void write_stl(const PanelMesh& m, const std::string& path);  // ASCII, fan-triangulated

}  // namespace bs::geom
