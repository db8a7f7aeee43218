// Influence matrix of the weak-scatterer BIM: potential rows at the free-surface nodes and
// normal-velocity rows at the body collocation points, for the desingularized free-surface point
// sources and the Hess-Smith body panels (with their bulge to the smooth hull); plus the matrices
// that give the vertical velocity at the nodes and the potential and gradient at the panels.
// The columns are independent and computed on the cores OpenBLAS uses (bim/parallel.hpp).
#include <cblas.h>

#include <algorithm>

#include "bim/parallel.hpp"
#include "bim/weak_scatterer.hpp"
#include "hydro/hess_smith.hpp"

namespace bs::bim {

int assembly_threads() {
  return std::max(1, openblas_get_num_threads());
}

// Column j < nf_: the free-surface point source j; column nf_ + q: the body panel q.
void WeakScatterer::assemble() {
  const int N = nf_ + nb_;
  A_.resize(N, N);
  Gz_.resize(nf_, N);
  Pb_.resize(nb_, N);
  for (auto& G : Gb_) G.resize(nb_, N);
  node_x_.resize(nf_);
  node_y_.resize(nf_);
  node_z_.resize(nf_);
  for (int i = 0; i < nf_; ++i) {
    const Vec3& x = node_[fs_index_[i]];
    node_x_[i] = x.x();
    node_y_[i] = x.y();
    node_z_[i] = x.z();
  }
  inner_rows_.clear();
  inner_of_row_.assign(nf_, -1);
  if (grid_.kind() == GridKind::Polar)
    for (int i = 0; i < nf_; ++i) {
      const int k = fs_index_[i], ring = grid_.ix(k);
      if (ring > 0 && active_[grid_.index(ring - 1, grid_.iy(k))]) continue;
      inner_of_row_[i] = static_cast<int>(inner_rows_.size());
      inner_rows_.push_back(i);
    }
  Gx1_.resize(inner_rows_.size(), N);
  Gy1_.resize(inner_rows_.size(), N);
  parallel_columns(N, assembly_threads(), [this](int col) {
    if (col < nf_)
      assemble_source_column(col);
    else
      assemble_panel_column(col - nf_);
  });
}

void WeakScatterer::assemble_source_column(int j) {
  const Vec3 xi = source_[fs_index_[j]];
  const double *nx = node_x_.data(), *ny = node_y_.data(), *nz = node_z_.data();
  double *a = &A_(0, j), *gz = &Gz_(0, j);  // column-major: the column is contiguous
  for (int i = 0; i < nf_; ++i) {
    const double dx = nx[i] - xi.x(), dy = ny[i] - xi.y(), dz = nz[i] - xi.z();
    const double r2 = dx * dx + dy * dy + dz * dz, r = std::sqrt(r2);
    a[i] = 1.0 / r;
    gz[i] = -dz / (r2 * r);
  }
  for (int m = 0; m < static_cast<int>(inner_rows_.size()); ++m) {
    const int i = inner_rows_[m];
    const double dx = nx[i] - xi.x(), dy = ny[i] - xi.y(), dz = nz[i] - xi.z();
    const double r2 = dx * dx + dy * dy + dz * dz, r3 = r2 * std::sqrt(r2);
    Gx1_(m, j) = -dx / r3;
    Gy1_(m, j) = -dy / r3;
  }
  for (int p = 0; p < nb_; ++p) {
    const hydro::Influence f = hydro::point_source(xi, curved_wet_.collocation[p]);
    A_(nf_ + p, j) = f.grad.dot(wet_.geom[p].normal);
    Pb_(p, j) = f.phi;
    for (int c = 0; c < 3; ++c) Gb_[c](p, j) = f.grad(c);
  }
}

void WeakScatterer::assemble_panel_column(int q) {
  const Vec3* v = wet_.poly(q);
  const int nv = wet_.size(q);
  const geom::PanelGeom& g = wet_.geom[q];
  const int col = nf_ + q;
  for (int i = 0; i < nf_; ++i) {
    const Vec3& x = node_[fs_index_[i]];
    const hydro::Influence f = hydro::source_panel(v, nv, g, x, opt_.far_factor);
    const hydro::Influence c = curved_wet_.bulge(q, wet_, x, opt_.far_factor);
    A_(i, col) = f.phi + c.phi;
    Gz_(i, col) = f.grad.z() + c.grad.z();
    if (const int m = inner_of_row_[i]; m >= 0) {
      Gx1_(m, col) = f.grad.x() + c.grad.x();
      Gy1_(m, col) = f.grad.y() + c.grad.y();
    }
  }
  for (int p = 0; p < nb_; ++p) {
    const geom::PanelGeom& gp = wet_.geom[p];
    hydro::Influence f;
    if (p == q) {
      f = hydro::source_panel_exact(v, nv, g, gp.centroid);
      // On the fluid (+n) side: normal part -2 pi, in-plane part as computed.
      // Curvature term of the true curved patch (as in hydro/added_mass.hpp).
      const double dn = -2 * kPi - 0.5 * curved_wet_.curvature[p] * f.phi;
      f.grad = f.grad - f.grad.dot(gp.normal) * gp.normal + dn * gp.normal;
    } else {
      // Flat panel + its bulge to the smooth hull, at the lifted collocation point.
      const Vec3& x = curved_wet_.collocation[p];
      f = hydro::source_panel(v, nv, g, x, opt_.far_factor);
      const hydro::Influence c = curved_wet_.bulge(q, wet_, x, opt_.far_factor);
      f.phi += c.phi;
      f.grad += c.grad;
    }
    A_(nf_ + p, col) = f.grad.dot(gp.normal);
    Pb_(p, col) = f.phi;
    for (int c = 0; c < 3; ++c) Gb_[c](p, col) = f.grad(c);
  }
}

}  // namespace bs::bim
