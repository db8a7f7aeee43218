// Constant-strength source panels (Hess & Smith 1964; the closed form as written by Newman 1986):
// the potential I(x) = int_S dS / |x - xi| of a flat polygon S with unit source density and its
// gradient, exact at any distance, with a monopole far field (A / r) beyond a stated switch
// distance. Also the simple (point) Rankine source the BIM places above the free surface.
//   I      = sum_k delta_k L_k - z Omega
//   grad I = - sum_k m_k L_k - Omega n
// z = (x - c) . n, m_k = outward in-plane normal of edge k, delta_k = (v_k - x) . m_k,
// L_k = ln((r_k + r_k+1 + d_k) / (r_k + r_k+1 - d_k)), Omega = signed solid angle of S seen
// from x (positive on the side n points to). Points on the panel plane count as on the +n side
// (n . grad I -> -2 pi there). docs/physics.md "Source panels".
// Checked against: brute-force quadrature, finite differences of I, the -2 pi jump, Gauss
// flux theorem and the far-field limit (tests/hydro/hess_smith_test.cpp).
#pragma once

#include "core/types.hpp"
#include "geometry/panels.hpp"

namespace bs::hydro {

struct Influence {
  double phi = 0;            // int dS / r
  Vec3 grad = Vec3::Zero();  // gradient with respect to the field point
};

// Exact influence of polygon v[0..n) (geometry g) at field point x.
Influence source_panel_exact(const Vec3* v, int n, const geom::PanelGeom& g, const Vec3& x);

// Exact inside far_factor x diameter of the centroid, monopole A/r beyond (far_factor <= 0:
// always exact).
Influence source_panel(const Vec3* v, int n, const geom::PanelGeom& g, const Vec3& x,
                       double far_factor);

// Point source of unit strength at xi: phi = 1/r.
inline Influence point_source(const Vec3& xi, const Vec3& x) {
  Vec3 d = x - xi;
  double r2 = d.squaredNorm(), r = std::sqrt(r2);
  return {1.0 / r, -d / (r2 * r)};
}

}  // namespace bs::hydro
