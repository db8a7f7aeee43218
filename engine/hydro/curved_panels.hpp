// Curved-panel corrections for the source problems (added mass, BIM body panels). Flat panels
// lie on chords of the smooth hull; a flat neighbour's influence on a collocation point is then
// wrong at O(h / R) - the same order as the self-panel curvature term - which made the floating
// hemisphere's heave A(inf) converge only at first order (+2.35 % at 16 x 9). Here each panel
// keeps its flat source sheet and gains a normal "bulge" w(xi) to the smooth surface; to first
// order in w the bulge acts as a dipole sheet of density sigma w along the panel normal nu:
//   dI(x)      = int_S w(xi) nu.(x - xi) / r^3 dS
//   grad dI(x) = int_S w(xi) [ nu / r^3 - 3 (nu.d) d / r^5 ] dS,   d = x - xi, r = |d|
// integrated with a 7-point degree-5 rule on each triangle of the panel's fan about its
// centroid, and as a point dipole of moment int w dS at the centroid beyond kBulgeNear (or
// far_factor, if smaller) panel diameters; the switch moves the hemisphere's A33 by < 0.01 %.
// Collocation points are the centroids lifted onto the smooth surface; the self panel keeps its
// flat value plus the curvature term. The smooth surface is Phong interpolation (alpha = 1/2, exact
// to leading order on a sphere) of crease-aware corner normals:
//   x*(p) = p + alpha sum_k lambda_k(p) [ (v_k - p) . n_k ] n_k,   w(p) = (x*(p) - p) . nu
// lambda_k = mean-value coordinates of p in the face polygon. docs/physics.md "Curved panels".
// Checked against: the floating hemisphere's heave A(inf) (tests/hydro/added_mass_test.cpp),
// zero bulge on flat faces, the exact sphere offset (tests/hydro/curved_panels_test.cpp).
#pragma once

#include <vector>

#include "core/types.hpp"
#include "geometry/panels.hpp"
#include "hydro/clip.hpp"
#include "hydro/hess_smith.hpp"

namespace bs::hydro {

// Distance (in panel diameters) beyond which a bulge acts as a point dipole.
constexpr double kBulgeNear = 1.5;

// Smooth-surface data of a hull mesh, in the body frame.
struct CurvedHull {
  geom::PanelMesh mesh;                          // the hull faces (body frame)
  std::vector<double> mean_curvature;            // per face (geom::face_mean_curvature)
  std::vector<std::vector<Vec3>> corner_normal;  // per face and corner
  std::vector<geom::PanelGeom> face_geom;        // per face
  double alpha = 0.5;                            // Phong shape factor

  // Normal offset (along the face normal, + outward) of the smooth surface above the point p
  // (body frame) of face f's plane.
  double offset(int f, const Vec3& p) const;
};

// Corner normals are the angle-weighted mean of the incident faces' normals within crease_deg
// of the face's own normal (so a deck edge stays sharp).
CurvedHull make_curved_hull(const geom::PanelMesh& m, double crease_deg = 60.0);

// The smooth surface's shape operator per face (body frame): the tangential gradient of its unit
// normal, S t = dn/dt for t in the face's plane (symmetric, zero along the face normal; I_t / R on
// a sphere of radius R, outward normals), the least-squares symmetric map of the corners' offsets
// from the centroid to their normals' changes.
std::vector<Mat3> face_shape_operators(const CurvedHull& h);

// Per-evaluation data of a posed, clipped wet surface (points in the inertial frame).
struct CurvedWet {
  std::vector<Vec3> collocation;  // lifted centroids
  std::vector<double> curvature;  // mean curvature of each panel's face (self term)
  std::vector<int> qstart{0};     // panel k's bulge points are q[qstart[k], qstart[k+1])
  std::vector<Vec3> qp;           // bulge quadrature points
  std::vector<double> qw;         // their weights: area x offset
  std::vector<double> moment;     // int w dS of each panel

  int count() const { return static_cast<int>(collocation.size()); }
  // wet = hull faces posed by x_inertial = X + R x_body and clipped.
  void build(const WetSurface& wet, const CurvedHull& hull, const Mat3& R, const Vec3& X);
  // Bulge correction of panel k (unit source density) at x: potential and gradient.
  Influence bulge(int k, const WetSurface& wet, const Vec3& x, double far_factor) const;
};

}  // namespace bs::hydro
