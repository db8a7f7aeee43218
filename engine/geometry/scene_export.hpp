// One moment of a run as meshes for Blender (`buoyscope export`): the frame snapshot turned into
// named triangle meshes with materials and written through assimp's exporter:
//   hull          the hull surface at its pose (white)
//   wetted        the wetted panels, triangulated (red-brown)
//   pendulum_arm  a thin cylinder from the pivot to the bob (grey)
//   pendulum_bob  a sphere at the bob (red)
//   free_surface  the model's free surface (incident + disturbance elevation), or the incident
//                 sea on a grid around the hull (blue)
// Formats: "gltf" (glTF 2, .gltf + .bin), "glb" (binary glTF 2), "obj" (+ .mtl), "ply" (the
// meshes merged, ASCII). glTF and OBJ are written Y-up (x, z, -y: their convention; Blender's
// importers turn them back to Z-up); PLY keeps buoyscope's Z-up coordinates.
// Checked by reading the files back with assimp (tests/geometry/scene_export_test.cpp).
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"
#include "scene/snapshot.hpp"

namespace bs::geom {

struct ExportMesh {
  explicit ExportMesh(std::string n = "", const Vec3& c = Vec3(0.8, 0.8, 0.8))
      : name(std::move(n)), color(c) {}
  std::string name;
  Vec3 color = Vec3(0.8, 0.8, 0.8);  // linear RGB
  std::vector<Vec3> vertices;        // inertial, Z-up
  std::vector<std::array<int, 3>> triangles;
};

// The meshes of a frame (those with no triangles are left out).
std::vector<ExportMesh> frame_meshes(const FrameSnapshot& s);

// The formats and the file extension of each.
const std::vector<std::pair<std::string, std::string>>& export_formats();

// Writes the meshes to path in format (see above). Throws InputError naming the format or the
// file (assimp's message included).
void export_meshes(const std::vector<ExportMesh>& meshes, const std::string& path,
                   const std::string& format);

}  // namespace bs::geom
