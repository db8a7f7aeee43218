// The free-surface grid of the BIM (Sec. 4.5): a tensor-product grid of nodes that follows the
// body's horizontal position. Axis spacing: `near_spacing` at the centre growing geometrically
// (ratio near_stretch) to `spacing` (= wavelength / nodes_per_wavelength), uniform out to
// `inner_half`, then a numerical beach of width `beach_width` whose spacing grows by `stretch`
// per node, with Newtonian damping nu(r) = nu_max ((r - inner_half) / beach_width)^2 (clamped
// to nu_max; r = horizontal distance from the grid centre). Each node carries its local area
// (D_m = sqrt(area)) and desingularization height L_d = l_d h_ref (D_m / h_ref)^alpha.
// Nodes inside the body's waterline (or closer than margin x D_m to it) are inactive.
// Checked against: node counts, symmetric spacing, finite-difference derivatives of
// polynomials on the stretched grid and the waterline mask of a circle (tests/bim/test_grid).
#pragma once

#include <array>
#include <vector>

#include "core/types.hpp"

namespace bs::bim {

struct GridSpec {
  double spacing = 0.064;             // inner spacing, m
  double near_spacing = 0;            // spacing at the centre (<= 0 or >= spacing: uniform)
  double near_stretch = 1.15;         // growth ratio from near_spacing to spacing
  double inner_half = 1.9;            // half-width of the inner region, m
  double beach_width = 1.9;           // m
  double stretch = 1.08;              // beach spacing growth ratio
  double damping_peak = 5.6;          // nu_max, 1/s
  double ld = 1, alpha = 1, ref = 1;  // desingularization law
};

class FreeSurfaceGrid {
 public:
  FreeSurfaceGrid() = default;
  explicit FreeSurfaceGrid(const GridSpec& spec);

  const GridSpec& spec() const { return spec_; }
  int n1() const { return static_cast<int>(axis_.size()); }
  int size() const { return n1() * n1(); }
  int ix(int k) const { return k % n1(); }
  int iy(int k) const { return k / n1(); }
  int index(int i, int j) const { return j * n1() + i; }
  const std::vector<double>& axis() const { return axis_; }
  Vec2 offset(int k) const { return {axis_[ix(k)], axis_[iy(k)]}; }
  double area(int k) const { return width_[ix(k)] * width_[iy(k)]; }
  double damping(int k) const { return nu_[k]; }
  double desing(int k) const { return ld_[k]; }
  double outer_half() const { return axis_.empty() ? 0.0 : axis_.back(); }

  // Horizontal gradient of nodal field f (one value per node) using active neighbours only:
  // three-point central differences on the non-uniform axis, one-sided (second order where two
  // neighbours exist, else first order) next to inactive nodes and at the edge.
  void gradient(const double* f, const std::vector<char>& active, std::vector<Vec2>& g) const;

  // Activity mask for a body whose waterline is the set of segments `wl` (inertial, only x and
  // y used) with the grid centred at `centre`: a node is inactive when inside the closed
  // waterline or within margin x D_m of it. Returns the number of active nodes.
  int mask(const Vec2& centre, const std::vector<std::array<Vec3, 2>>& wl, double margin,
           std::vector<char>& active) const;

 private:
  double derivative(const double* f, const std::vector<char>& active, int k, int dim) const;
  GridSpec spec_;
  std::vector<double> axis_, width_;
  std::vector<double> nu_, ld_;
};

}  // namespace bs::bim
