// Drift-force diagnostics of the weak-scatterer BIM (BimLoads): the waterline band of the
// disturbance elevation and the far-field momentum flux through a control circle. Equations in
// docs/physics.md "Weak-scatterer BIM: drift force budget".
#include <array>
#include <cmath>

#include "bim/weak_scatterer.hpp"
#include "hydro/hess_smith.hpp"

namespace bs::bim {

namespace {

// 12-point Gauss-Legendre nodes and weights on [-1, 1].
const std::array<double, 12> kGx = {-0.9815606342467192, -0.9041172563704749, -0.7699026741943047,
                                    -0.5873179542866175, -0.3678314989981802, -0.1252334085114689,
                                    0.1252334085114689,  0.3678314989981802,  0.5873179542866175,
                                    0.7699026741943047,  0.9041172563704749,  0.9815606342467192};
const std::array<double, 12> kGw = {0.0471753363865118, 0.1069393259953184, 0.1600783285433462,
                                    0.2031674267230659, 0.2334925365383548, 0.2491470458134028,
                                    0.2491470458134028, 0.2334925365383548, 0.2031674267230659,
                                    0.1600783285433462, 0.1069393259953184, 0.0471753363865118};

}  // namespace

// eta1 at horizontal point p: the value at p of the least-squares plane through the active nodes
// within 2.5 local spacings (the nearest active nodes when fewer than three are that close).
double WeakScatterer::eta1_at(const Vec2& p, const double* eta) const {
  const double reach = 2.5 * grid_.spec().spacing;
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  int n = 0;
  for (int i = 0; i < nf_; ++i) {
    const int k = fs_index_[i];
    const Vec2 d = node_[k].head<2>() - p;
    const double r = d.norm();
    if (r > reach) continue;
    const double w = 1.0 / (r + 0.1 * reach);  // the closest nodes weigh most
    const Eigen::Vector3d a(1.0, d.x(), d.y());
    AtA += w * a * a.transpose();
    Atb += w * a * eta[k];
    ++n;
  }
  if (n < 3) return 0.0;
  return AtA.ldlt().solve(Atb)(0);
}

// -1/2 rho g sum eta1^2 n dl / |n_h| over the wet panels' edges on the incident surface.
Vec3 WeakScatterer::waterline_force(const BodyState& b, const double* eta) const {
  Vec3 F = Vec3::Zero();
  if (!hull_) return F;
  const hydro::WaveLevel level(waves_, b.t);
  const double eps = 1e-7 * std::max(1.0, grid_.spec().spacing);
  for (int p = 0; p < wet_.count(); ++p) {
    if (!wet_.cut[p]) continue;
    const Vec3* v = wet_.poly(p);
    const int m = wet_.size(p);
    const Vec3& n = wet_.geom[p].normal;
    const double nh = std::max(n.head<2>().norm(), 0.2);  // the band's slant length per height
    for (int e = 0; e < m; ++e) {
      const Vec3 &a = v[e], &c = v[(e + 1) % m];
      if (std::abs(level(a)) > eps || std::abs(level(c)) > eps) continue;
      const double len = (c - a).norm();
      if (!(len > 0)) continue;
      const double e1 = eta1_at(0.5 * (a + c).head<2>(), eta);
      F -= 0.5 * opt_.rho * opt_.g * e1 * e1 * len / nh * n;
    }
  }
  return F;
}

Vec3 WeakScatterer::disturbance_velocity(const Vec3& x) const {
  Vec3 u = Vec3::Zero();
  for (int j = 0; j < nf_; ++j) {
    const double s = X_(j, 0) + X_(j, 1);
    u += s * hydro::point_source(source_[fs_index_[j]], x).grad;
  }
  for (int q = 0; q < nb_; ++q) {
    const double s = X_(nf_ + q, 0) + X_(nf_ + q, 1);
    const hydro::Influence f =
        hydro::source_panel(wet_.poly(q), wet_.size(q), wet_.geom[q], x, opt_.far_factor);
    const hydro::Influence c = curved_wet_.bulge(q, wet_, x, opt_.far_factor);
    u += s * (f.grad + c.grad);
  }
  return u;
}

// Mean horizontal force from the momentum flux through the vertical cylinder over the polar
// ring nearest to far_field_radius (instantaneous integrand; its time mean is the estimate):
//   F = -sum_ring [ 1/2 rho g eta^2 n + rho int_{-L}^{0} (u (u - U_s).n - 1/2 |u|^2 n) dz ] dl
// for the total field minus the same for the incident field alone (whose mean flux through a
// closed circle vanishes), u = grad phi0 + grad phi1, U_s the circle's own velocity.
Vec3 WeakScatterer::far_field_force(const BodyState& b, const double* eta) const {
  if (grid_.kind() != GridKind::Polar || nf_ == 0 || X_.rows() != nf_ + nb_) return Vec3::Zero();
  int ring = 0;
  for (int i = 1; i < grid_.nx(); ++i)
    if (std::abs(grid_.axis(i) - opt_.far_field_radius) <
        std::abs(grid_.axis(ring) - opt_.far_field_radius))
      ring = i;
  const double R = grid_.axis(ring), L = 3.0 / opt_.k_ref, rho = opt_.rho, g = opt_.g;
  const int nt = grid_.ny();
  const double dl = 2 * kPi * R / nt;
  const Vec3 Us(b.V.x(), b.V.y(), 0.0);
  Vec3 F = Vec3::Zero();
  for (int j = 0; j < nt; ++j) {
    const int k = grid_.index(ring, j);
    if (!active_[k]) continue;
    const Vec2 off = grid_.offset(k);
    const Vec3 n(off.x() / R, off.y() / R, 0.0);
    const Vec2 p = b.x.head<2>() + off;
    const double e0 = waves_.elevation(p.x(), p.y(), b.t), e1 = eta[k];
    Vec3 flux = 0.5 * rho * g * ((e0 + e1) * (e0 + e1) - e0 * e0) * n;
    for (size_t q = 0; q < kGx.size(); ++q) {
      const double z = -0.5 * L * (1 - kGx[q]), w = 0.5 * L * kGw[q];
      const Vec3 x(p.x(), p.y(), z);
      const Vec3 u0 = waves_.enabled() ? waves_.at(x, b.t).vel : Vec3::Zero();
      const Vec3 u = u0 + disturbance_velocity(x);
      const Vec3 tot = u * (u - Us).dot(n) - 0.5 * u.squaredNorm() * n;
      const Vec3 inc = u0 * (u0 - Us).dot(n) - 0.5 * u0.squaredNorm() * n;
      flux += rho * w * (tot - inc);
    }
    F -= flux * dl;
  }
  return F;
}

}  // namespace bs::bim
