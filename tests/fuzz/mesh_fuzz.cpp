// Fuzz target: the bytes of a mesh file in one format (BUOYSCOPE_MESH_EXT: stl for ASCII and
// binary STL, obj, ply, gltf for glTF JSON and binary .glb) -> assimp -> the hull checks
// (load_hull_mesh: closed, oriented, no degenerate faces; inward meshes flipped, warped faces
// split) -> the panels the hydro models integrate on: volume integrals, per-face geometry,
// quadrature, curvature, the wet part below a plane and its hydrostatics, the equilibrium heave.
// Properties: an accepted mesh passes check_mesh again, encloses a positive finite volume, and
// every number derived from it is finite. assimp runs in a child process (geometry/mesh_io.cpp),
// so a crash or hang of assimp itself shows as an InputError here; its own fuzzing is upstream's.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "fuzz.hpp"
#include "geometry/mesh_io.hpp"
#include "hydro/clip.hpp"
#include "hydro/hydrostatics.hpp"

#ifndef BUOYSCOPE_MESH_EXT
#error "BUOYSCOPE_MESH_EXT (stl, obj, ply, gltf) selects the format"
#endif

// A file the reader hangs on costs 1 s (not 20): the reader's limit is what is tested.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  bs::geom::set_mesh_reader_limit(1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string ext = BUOYSCOPE_MESH_EXT;
  if (ext == "gltf" && size >= 4 && std::memcmp(data, "glTF", 4) == 0) ext = "glb";
  const std::string path = bs::fuzz::write_input("hull." + ext, data, size);
  bs::fuzz::expect_user_errors([&] {
    const bs::geom::LoadedMesh lm = bs::geom::load_hull_mesh(path);
    const bs::geom::PanelMesh& m = lm.mesh;
    bs::fuzz::require(bs::geom::check_mesh(m).ok(), "an accepted hull passes the checks");
    const bs::geom::VolumeProps vp = bs::geom::volume_properties(m);
    bs::fuzz::require(std::isfinite(vp.volume) && vp.volume > 0 && vp.centroid.allFinite() &&
                          std::isfinite(vp.surface_area),
                      "an accepted hull encloses a positive finite volume");
    std::vector<bs::geom::QuadPoint> q;
    std::vector<bs::Vec3> poly;
    for (const auto& f : m.faces) {
      poly.clear();
      for (int i : f) poly.push_back(m.vertices[static_cast<size_t>(i)]);
      const bs::geom::PanelGeom g = bs::geom::polygon_geometry(poly);
      bs::fuzz::require(g.centroid.allFinite() && g.normal.allFinite() && g.area > 0,
                        "every face of an accepted hull has a finite geometry");
      bs::geom::polygon_quadrature(poly.data(), static_cast<int>(poly.size()), 2, q);
    }
    for (double h : bs::geom::face_mean_curvature(m))
      bs::fuzz::require(std::isfinite(h), "finite face curvature");
    // The wet part below the horizontal plane through the centroid, as a hydro model cuts it.
    bs::hydro::WetSurface wet;
    bs::hydro::clip_mesh(m.vertices, m.faces, bs::hydro::PlaneLevel(vp.centroid), wet);
    bs::fuzz::require(std::isfinite(wet.area()), "finite wetted area");
    const auto hs = bs::hydro::calm_water_hydrostatics(wet, bs::Vec3::Zero(), 1000.0, 9.81,
                                                       500.0 * vp.volume, vp.centroid);
    bs::fuzz::require(hs.stiffness.allFinite(), "finite hydrostatic stiffness");
    bs::hydro::equilibrium_heave(m, bs::Mat3::Identity(), bs::Vec3::Zero(), 1000.0,
                                 500.0 * vp.volume);
  });
  return 0;
}
