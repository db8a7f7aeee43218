// Free-surface grid construction, derivatives and waterplane mask; see grid.hpp.
#include "bim/grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace bs::bim {

namespace {
// Positions from x0 outward: graded start, uniform inner region, stretched beach.
std::vector<double> ray(const GridSpec& s, double x0, double h0) {
  std::vector<double> out;
  double x = x0, h = h0;
  const bool graded = s.near_spacing > 0 && s.near_spacing < s.spacing;
  out.push_back(x);
  while (x < s.inner_half - 1e-9 * s.spacing) {
    x += h;
    out.push_back(x);
    if (graded && h < s.spacing) h = std::min(s.spacing, h * std::max(1.0, s.near_stretch));
  }
  const double outer = s.inner_half + s.beach_width;
  h = s.spacing;
  while (x < outer - 1e-9 * s.spacing) {
    h *= s.stretch;
    x += h;
    out.push_back(x);
  }
  return out;
}
std::vector<double> widths(const std::vector<double>& a) {
  const int n = static_cast<int>(a.size());
  std::vector<double> w(n, 0);
  for (int i = 0; i < n; ++i) {
    double lo = i > 0 ? 0.5 * (a[i] - a[i - 1]) : -1;
    double hi = i + 1 < n ? 0.5 * (a[i + 1] - a[i]) : -1;
    if (lo < 0) lo = hi;
    if (hi < 0) hi = lo;
    w[i] = lo + hi;
  }
  return w;
}
}  // namespace

FreeSurfaceGrid::FreeSurfaceGrid(const GridSpec& s) : spec_(s) {
  if (!(s.spacing > 0) || !(s.inner_half > 0) || s.hole_radius < 0)
    throw std::runtime_error("free-surface grid: spacing and inner radius must be > 0");
  const bool graded = s.near_spacing > 0 && s.near_spacing < s.spacing;
  const double h0 = graded ? s.near_spacing : s.spacing;
  if (s.kind == GridKind::Cartesian) {
    std::vector<double> half = ray(s, 0.5 * h0, h0);
    ax_.clear();
    for (auto it = half.rbegin(); it != half.rend(); ++it) ax_.push_back(-*it);
    for (double v : half) ax_.push_back(v);
    nx_ = ny_ = static_cast<int>(ax_.size());
    const std::vector<double> w = widths(ax_);
    off_.resize(size());
    area_.resize(size());
    for (int k = 0; k < size(); ++k) {
      off_[k] = Vec2(ax_[ix(k)], ax_[iy(k)]);
      area_[k] = w[ix(k)] * w[iy(k)];
    }
    outer_ = ax_.back();
  } else {
    if (!(s.hole_radius < s.inner_half))
      throw std::runtime_error("free-surface grid: hole radius must be below the inner radius");
    ax_ = ray(s, s.hole_radius, h0);
    nx_ = static_cast<int>(ax_.size());
    ny_ = s.ring_nodes > 0 ? s.ring_nodes
                           : std::max(16, static_cast<int>(std::round(2 * kPi * ax_[0] / h0)));
    const double dth = 2 * kPi / ny_;
    std::vector<double> w = widths(ax_);
    w[0] = 0.5 * (ax_[1] - ax_[0]);  // the first ring owns only the strip outside it
    off_.resize(size());
    area_.resize(size());
    for (int k = 0; k < size(); ++k) {
      const double r = ax_[ix(k)], th = dth * iy(k);
      off_[k] = Vec2(r * std::cos(th), r * std::sin(th));
      const double rc = ix(k) == 0 ? r + 0.25 * w[0] : r;
      area_[k] = rc * dth * w[ix(k)];
    }
    outer_ = ax_.back();
  }
  hmin_ = 1e300;
  for (size_t i = 1; i < ax_.size(); ++i) hmin_ = std::min(hmin_, ax_[i] - ax_[i - 1]);
  if (s.kind == GridKind::Polar) hmin_ = std::min(hmin_, 2 * kPi * ax_[0] / ny_);
  nu_.assign(size(), 0);
  ld_.assign(size(), 0);
  for (int k = 0; k < size(); ++k) {
    const double r = off_[k].norm();
    if (s.beach_width > 0 && r > s.inner_half) {
      const double q = std::min(1.0, (r - s.inner_half) / s.beach_width);
      nu_[k] = s.damping_peak * q * q;
    }
    const double dm = std::sqrt(area_[k]);
    ld_[k] = s.ld * s.ref * std::pow(dm / s.ref, s.alpha);
  }
}

void lagrange_derivative_weights(const double* x, int at, double* w) {
  const double x0 = x[at];
  for (int a = 0; a < 4; ++a) {
    if (a == at) {
      double s = 0;
      for (int b = 0; b < 4; ++b)
        if (b != at) s += 1.0 / (x0 - x[b]);
      w[a] = s;
      continue;
    }
    double p = 1.0 / (x[a] - x0);
    for (int b = 0; b < 4; ++b)
      if (b != a && b != at) p *= (x0 - x[b]) / (x[a] - x[b]);
    w[a] = p;
  }
}

double FreeSurfaceGrid::d_axis(const double* f, const std::vector<char>& active, int k, int dim,
                               int side) const {
  const bool periodic = dim == 1 && kind() == GridKind::Polar;
  const int n = dim == 0 ? nx_ : ny_;
  const int i = dim == 0 ? ix(k) : iy(k);
  auto wrap = [&](int m) { return periodic ? (m % n + n) % n : m; };
  auto at = [&](int m) { return dim == 0 ? index(wrap(m), iy(k)) : index(ix(k), wrap(m)); };
  auto ok = [&](int m) { return (periodic || (m >= 0 && m < n)) && active[at(m)]; };
  const double dth = 2 * kPi / ny_;
  auto pos = [&](int m) { return periodic ? m * dth : (dim == 0 ? ax_[m] : ax_[m]); };
  bool L = ok(i - 1), R = ok(i + 1);
  // Upwind-biased: two nodes on the requested side and one on the other, third order (the
  // Lagrange derivative weights on the actual node positions).
  if (side != 0 && L && R && ok(i + 2 * side)) {
    const int m[4] = {i - side, i, i + side, i + 2 * side};
    double x[4], w[4];
    for (int a = 0; a < 4; ++a) x[a] = pos(m[a]);
    lagrange_derivative_weights(x, 1, w);
    double d = 0;
    for (int a = 0; a < 4; ++a) d += w[a] * f[at(m[a])];
    return d;
  }
  // No active node on the requested side (the first ring where the relative flow comes out of
  // the hull, an edge of the mask): nothing upwind to take values from; the downwind one-sided
  // difference would be anti-dissipative (it grows the innermost ring at U > 0.2 m/s). The node
  // keeps its value as it moves with the grid, i.e. with the body.
  if (side != 0 && !ok(i + side)) return 0.0;
  // Else upwind: the second-order one-sided difference from the requested side when that side has
  // two active neighbours (else the usual choice, central where possible).
  if (side > 0 && R && ok(i + 2)) L = false;
  if (side < 0 && L && ok(i - 2)) R = false;
  if (L && R) {
    const double h1 = pos(i) - pos(i - 1), h2 = pos(i + 1) - pos(i);
    return -h2 / (h1 * (h1 + h2)) * f[at(i - 1)] + (h2 - h1) / (h1 * h2) * f[k] +
           h1 / (h2 * (h1 + h2)) * f[at(i + 1)];
  }
  if (R) {
    const double h1 = pos(i + 1) - pos(i);
    if (ok(i + 2)) {
      const double h2 = pos(i + 2) - pos(i + 1);
      return -(2 * h1 + h2) / (h1 * (h1 + h2)) * f[k] + (h1 + h2) / (h1 * h2) * f[at(i + 1)] -
             h1 / (h2 * (h1 + h2)) * f[at(i + 2)];
    }
    return (f[at(i + 1)] - f[k]) / h1;
  }
  if (L) {
    const double h1 = pos(i) - pos(i - 1);
    if (ok(i - 2)) {
      const double h2 = pos(i - 1) - pos(i - 2);
      return (2 * h1 + h2) / (h1 * (h1 + h2)) * f[k] - (h1 + h2) / (h1 * h2) * f[at(i - 1)] +
             h1 / (h2 * (h1 + h2)) * f[at(i - 2)];
    }
    return (f[k] - f[at(i - 1)]) / h1;
  }
  return 0.0;
}

void FreeSurfaceGrid::gradient(const double* f, const std::vector<char>& active,
                               std::vector<Vec2>& g) const {
  g.assign(size(), Vec2::Zero());
  for (int k = 0; k < size(); ++k) {
    if (!active[k]) continue;
    const double a = d_axis(f, active, k, 0), b = d_axis(f, active, k, 1);
    if (kind() == GridKind::Cartesian) {
      g[k] = Vec2(a, b);
    } else {
      const double r = ax_[ix(k)], th = 2 * kPi / ny_ * iy(k);
      const Vec2 er(std::cos(th), std::sin(th)), et(-std::sin(th), std::cos(th));
      g[k] = a * er + (b / r) * et;
    }
  }
}

void FreeSurfaceGrid::advection(const double* f, const std::vector<char>& active, const Vec2& U,
                                std::vector<double>& out) const {
  out.assign(size(), 0.0);
  for (int k = 0; k < size(); ++k) {
    if (!active[k]) continue;
    // f_t = U . grad f carries f at -U relative to the grid: the upwind side is along +U.
    if (kind() == GridKind::Cartesian) {
      out[k] = U.x() * d_axis(f, active, k, 0, U.x() > 0 ? 1 : -1) +
               U.y() * d_axis(f, active, k, 1, U.y() > 0 ? 1 : -1);
    } else {
      const double r = ax_[ix(k)], th = 2 * kPi / ny_ * iy(k);
      const double ur = U.dot(Vec2(std::cos(th), std::sin(th)));
      const double ut = U.dot(Vec2(-std::sin(th), std::cos(th)));
      out[k] = ur * d_axis(f, active, k, 0, ur > 0 ? 1 : -1) +
               ut / r * d_axis(f, active, k, 1, ut > 0 ? 1 : -1);
    }
  }
}

std::vector<std::array<int, 4>> FreeSurfaceGrid::cells() const {
  std::vector<std::array<int, 4>> c;
  const bool polar = kind() == GridKind::Polar;
  const int jmax = polar ? ny_ : ny_ - 1;
  for (int j = 0; j < jmax; ++j)
    for (int i = 0; i + 1 < nx_; ++i) {
      const int j1 = polar ? (j + 1) % ny_ : j + 1;
      c.push_back({index(i, j), index(i + 1, j), index(i + 1, j1), index(i, j1)});
    }
  return c;
}

namespace {
// One segment's part of the point-in-polygon and distance tests for point p: counts the
// crossing of the ray +x from p and lowers dmin to the distance from p.
void segment_test(const Vec2& a, const Vec2& b, const Vec2& p, int& crossings, double& dmin) {
  if ((a.y() > p.y()) != (b.y() > p.y())) {
    const double xc = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
    if (xc > p.x()) ++crossings;
  }
  const Vec2 ab = b - a;
  const double L2 = ab.squaredNorm();
  const double u = L2 > 0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  dmin = std::min(dmin, (a + u * ab - p).norm());
}

// Is p inside polygon v (any orientation) or within reach of its boundary?
bool covered(const std::vector<Vec2>& v, const Vec2& p, double reach) {
  const int n = static_cast<int>(v.size());
  int crossings = 0;
  double dmin = 1e300;
  for (int i = 0; i < n; ++i) segment_test(v[i], v[(i + 1) % n], p, crossings, dmin);
  return crossings % 2 == 1 || dmin <= reach;
}
}  // namespace

int FreeSurfaceGrid::mask(const Vec2& centre, const std::vector<std::array<Vec3, 2>>& wl,
                          double margin, std::vector<char>& active,
                          const std::vector<std::vector<Vec2>>* covers) const {
  active.assign(size(), 1);
  if (wl.empty()) return size();
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& s : wl)
    for (const Vec3& p : s) {
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
    }
  if (covers)
    for (const auto& c : *covers)
      for (const Vec2& p : c) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
  int count = 0;
  for (int k = 0; k < size(); ++k) {
    const Vec2 p = centre + offset(k);
    const double reach = margin * std::sqrt(area(k));
    bool out = p.x() < lo.x() - reach || p.x() > hi.x() + reach || p.y() < lo.y() - reach ||
               p.y() > hi.y() + reach;
    if (!out) {
      // Inside: crossings of the ray +x with the (unordered) waterline segments.
      int crossings = 0;
      double dmin = 1e300;
      for (const auto& s : wl) segment_test(s[0].head<2>(), s[1].head<2>(), p, crossings, dmin);
      out = (crossings % 2 == 0) && dmin > reach;
      if (out && covers)
        for (const auto& c : *covers)
          if (covered(c, p, reach)) {
            out = false;
            break;
          }
    }
    active[k] = out ? 1 : 0;
    count += active[k];
  }
  return count;
}

}  // namespace bs::bim
