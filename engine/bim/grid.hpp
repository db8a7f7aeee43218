// The free-surface grid of the BIM (Sec. 4.5): nodes that follow the body's horizontal
// position, on one of two layouts:
//   polar (default with a body): rings r_i around the body's vertical axis from
//     r0 = hole_radius outward, n_theta nodes per ring (default round(2 pi r0 / h0), at least
//     16: the spacing along the first ring equals the first radial spacing h0, so that no node
//     spacing is smaller than h0 - the explicit time step is limited by the smallest spacing);
//   cartesian (the free surface alone): a tensor-product grid symmetric about the centre.
// Radial/axis spacing: `near_spacing` at the start growing geometrically (near_stretch) to
// `spacing` (= wavelength / nodes_per_wavelength), uniform out to `inner_half`, then a numerical
// beach of width `beach_width` whose spacing grows by `stretch` per node, with Newtonian damping
// nu(r) = nu_max ((r - inner_half) / beach_width)^2 (clamped to nu_max; r = horizontal distance
// from the grid centre). Each node carries its local area (D_m = sqrt(area)) and its
// desingularization height L_d = l_d h_ref (D_m / h_ref)^alpha.
// Nodes inside the body's waterline (or closer than margin x D_m to it) are inactive.
// Checked against: spacing and symmetry, finite-difference derivatives of polynomials on both
// layouts, the waterline mask of a circle (tests/bim/grid_test.cpp).
#pragma once

#include <array>
#include <vector>

#include "core/types.hpp"

namespace bs::bim {

enum class GridKind { Cartesian, Polar };

struct GridSpec {
  GridKind kind = GridKind::Cartesian;
  double spacing = 0.064;      // inner spacing, m
  double near_spacing = 0;     // spacing at the start (<= 0 or >= spacing: uniform)
  double near_stretch = 1.15;  // growth ratio from near_spacing to spacing
  double hole_radius = 0;      // polar: radius of the first ring
  int ring_nodes = 0;          // polar: nodes per ring (0: ring spacing = first radial spacing)
  double inner_half = 1.9;     // outer edge of the inner region, m
  double beach_width = 1.9;    // m
  double stretch = 1.08;       // beach spacing growth ratio
  double damping_peak = 5.6;   // nu_max, 1/s
  double ld = 2, alpha = 1, ref = 1;  // desingularization law (hydro.bim.desing_* defaults)
};

// Weights w of the derivative at x[at] of the cubic through the four points x[0..3]:
// f'(x[at]) = sum w[a] f[a] (Lagrange basis derivatives; distinct nodes in any order).
void lagrange_derivative_weights(const double* x, int at, double* w);

class FreeSurfaceGrid {
 public:
  FreeSurfaceGrid() = default;
  explicit FreeSurfaceGrid(const GridSpec& spec);

  const GridSpec& spec() const { return spec_; }
  GridKind kind() const { return spec_.kind; }
  // Structured size: cartesian nx = ny = axis nodes; polar nx = rings, ny = nodes per ring.
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int size() const { return nx_ * ny_; }
  int ix(int k) const { return k % nx_; }
  int iy(int k) const { return k / nx_; }
  int index(int i, int j) const { return j * nx_ + i; }
  const Vec2& offset(int k) const { return off_[k]; }
  double area(int k) const { return area_[k]; }
  double damping(int k) const { return nu_[k]; }
  double desing(int k) const { return ld_[k]; }
  double outer_radius() const { return outer_; }
  // Polar: the radius of ring i (0 <= i < nx()); cartesian: axis coordinate i.
  double axis(int i) const { return ax_[i]; }
  // Smallest spacing between neighbouring nodes (sets the explicit time-step limit).
  double min_spacing() const { return hmin_; }

  // Horizontal gradient of nodal field f (one value per node) using active neighbours only:
  // three-point differences on the non-uniform axes (x, y, or r, theta periodic), one-sided
  // (second order where two neighbours exist, else first order) next to inactive nodes and at
  // edges; polar: grad = f_r e_r + f_theta / r e_theta.
  void gradient(const double* f, const std::vector<char>& active, std::vector<Vec2>& g) const;
  // U . grad f at every active node, per grid direction: third-order upwind-biased differences
  // (nodes i-1, i, i+1, i+2 with i+1, i+2 on the side along +U, where f_t = U . grad f takes its
  // values from); second-order one-sided, or central, where the mask or the grid edge cuts that
  // stencil; zero where no active node lies on the upwind side (inflow from the hull: for Phi
  // the weak-scatterer model adds the radial part there from the source field). The
  // moving-grid term of the free-surface conditions (docs/physics.md "Moving-grid term").
  void advection(const double* f, const std::vector<char>& active, const Vec2& U,
                 std::vector<double>& out) const;

  // Quadrilateral cells (node indices, counter-clockwise) for drawing.
  std::vector<std::array<int, 4>> cells() const;

  // Activity mask for a body whose waterline is the set of segments `wl` (inertial, only x and
  // y used) with the grid centred at `centre`: a node is inactive when inside the closed
  // waterline or within margin x D_m of it, or - with `covers` - inside (or within the margin of)
  // one of those horizontal polygons: the projections of the wet panels that face upwards
  // (hull overhanging under the surface, a submerged deck). Returns the number of active nodes.
  int mask(const Vec2& centre, const std::vector<std::array<Vec3, 2>>& wl, double margin,
           std::vector<char>& active, const std::vector<std::vector<Vec2>>* covers = nullptr) const;

 private:
  // d f / d axis at node k: central where both neighbours are active, else one-sided (second
  // order with two neighbours); side > 0 / < 0 asks for the forward / backward second-order
  // one-sided difference (upwinding) when that side has two active neighbours.
  double d_axis(const double* f, const std::vector<char>& active, int k, int dim,
                int side = 0) const;
  GridSpec spec_;
  int nx_ = 0, ny_ = 0;
  std::vector<double> ax_;  // cartesian axis or polar ring radii
  double outer_ = 0, hmin_ = 0;
  std::vector<Vec2> off_;
  std::vector<double> area_, nu_, ld_;
};

}  // namespace bs::bim
