// Flat polygonal panels: geometry (Newell normal, area, centroid, diameter), quadrature rules on
// polygons, closed-mesh checks (closed, consistently oriented, no degenerate faces) and volume
// properties by the divergence theorem. The shared geometry layer of every hydro model and of
// the BIM (docs/physics.md "Panels"). Checked against: analytic areas, volumes and moments of
// boxes, spheres and polygons (tests/geometry/panels_test.cpp).
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"

namespace bs::geom {

// A polygon mesh: faces index `vertices`, counter-clockwise seen from outside (outward normal).
struct PanelMesh {
  std::vector<Vec3> vertices;
  std::vector<std::vector<int>> faces;
  int face_count() const { return static_cast<int>(faces.size()); }
};

// Geometry of one flat (or nearly flat) polygon.
struct PanelGeom {
  Vec3 centroid = Vec3::Zero();  // area centroid
  Vec3 normal = Vec3::UnitZ();   // unit normal (Newell), right-handed with the vertex order
  double area = 0;
  double diameter = 0;  // largest vertex-vertex distance
};

PanelGeom polygon_geometry(const Vec3* v, int n);
inline PanelGeom polygon_geometry(const std::vector<Vec3>& v) {
  return polygon_geometry(v.data(), static_cast<int>(v.size()));
}
// Largest distance of a vertex from the least-squares plane through the centroid.
double polygon_nonplanarity(const std::vector<Vec3>& v, const PanelGeom& g);

// Quadrature point on a polygon (weights sum to the area).
struct QuadPoint {
  Vec3 x;
  double w;
};
// Fan triangulation from vertex 0 with a triangle rule exact to `degree` (1: centroid, 2: three
// points, 5: seven-point Radon rule). Appends to `out`. Exact for convex planar polygons.
void polygon_quadrature(const Vec3* v, int n, int degree, std::vector<QuadPoint>& out);
// The same with the polygon's unit normal already known.
void polygon_quadrature(const Vec3* v, int n, const Vec3& normal, int degree,
                        std::vector<QuadPoint>& out);

// Volume integrals of a closed, outward-oriented polyhedral surface.
struct VolumeProps {
  double volume = 0;
  Vec3 centroid = Vec3::Zero();
  double surface_area = 0;
};
VolumeProps volume_properties(const PanelMesh& m);

// Result of checking a mesh for use as a hull. `errors` lists each problem (face indices, why);
// empty means usable.
struct MeshCheck {
  std::vector<std::string> errors;
  int degenerate_faces = 0, open_edges = 0, nonmanifold_edges = 0, misoriented_edges = 0;
  double max_nonplanarity = 0;  // relative to the face diameter
  bool inward = false;          // consistently oriented but with inward normals
  bool ok() const { return errors.empty(); }
};
// `area_tol`: faces with area below area_tol * (bounding-box diagonal)^2 are degenerate.
MeshCheck check_mesh(const PanelMesh& m, double area_tol = 1e-12);

// Mean curvature H = (k1 + k2) / 2 of each face (positive where convex seen from outside),
// from the dihedral angles of its edges: int H dA ~ sum_e l_e theta_e / 2, each edge shared
// half-and-half by its two faces. Edges sharper than `crease_deg` are creases and count zero.
std::vector<double> face_mean_curvature(const PanelMesh& m, double crease_deg = 60.0);

// Reverse every face (inward <-> outward).
void flip_faces(PanelMesh& m);

// Split every face into triangles (fan from vertex 0), e.g. to write STL.
PanelMesh triangulate(const PanelMesh& m);

// UV sphere of `radius` about `centre` with `nphi` sections around z and `ntheta` bands pole to
// pole, vertices on the sphere (tests: added mass of a sphere in unbounded fluid).
PanelMesh make_uv_sphere(double radius, int nphi, int ntheta, const Vec3& centre = Vec3::Zero());

}  // namespace bs::geom
