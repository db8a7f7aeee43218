// Free-surface grid construction, derivatives and waterplane mask; see grid.hpp.
#include "bim/grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace bs::bim {

FreeSurfaceGrid::FreeSurfaceGrid(const GridSpec& s) : spec_(s) {
  if (!(s.spacing > 0) || !(s.inner_half > 0)) throw std::runtime_error("grid: bad spacing");
  // Positive half axis.
  std::vector<double> half;
  double x = 0, h = s.spacing;
  const bool graded = s.near_spacing > 0 && s.near_spacing < s.spacing;
  if (graded) h = s.near_spacing;
  x = 0.5 * h;
  half.push_back(x);
  while (x < s.inner_half - 1e-12 * s.spacing) {
    if (graded && h < s.spacing) h = std::min(s.spacing, h * std::max(1.0, s.near_stretch));
    x += h;
    half.push_back(x);
  }
  const double outer = s.inner_half + s.beach_width;
  h = s.spacing;
  while (x < outer - 1e-12 * s.spacing) {
    h *= s.stretch;
    x += h;
    half.push_back(x);
  }
  axis_.clear();
  for (auto it = half.rbegin(); it != half.rend(); ++it) axis_.push_back(-*it);
  for (double v : half) axis_.push_back(v);
  const int n = n1();
  width_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    double lo = i > 0 ? 0.5 * (axis_[i] - axis_[i - 1]) : 0.0;
    double hi = i + 1 < n ? 0.5 * (axis_[i + 1] - axis_[i]) : 0.0;
    if (i == 0) lo = hi;
    if (i + 1 == n) hi = lo;
    width_[i] = lo + hi;
  }
  nu_.assign(size(), 0);
  ld_.assign(size(), 0);
  for (int k = 0; k < size(); ++k) {
    const double r = offset(k).norm();
    if (s.beach_width > 0 && r > s.inner_half) {
      const double q = std::min(1.0, (r - s.inner_half) / s.beach_width);
      nu_[k] = s.damping_peak * q * q;
    }
    const double dm = std::sqrt(area(k));
    ld_[k] = s.ld * s.ref * std::pow(dm / s.ref, s.alpha);
  }
}

double FreeSurfaceGrid::derivative(const double* f, const std::vector<char>& active, int k,
                                   int dim) const {
  const int n = n1();
  const int i = dim == 0 ? ix(k) : iy(k);
  auto at = [&](int m) { return dim == 0 ? index(m, iy(k)) : index(ix(k), m); };
  auto ok = [&](int m) { return m >= 0 && m < n && active[at(m)]; };
  const double* a = axis_.data();
  const bool L = ok(i - 1), R = ok(i + 1);
  if (L && R) {
    const double h1 = a[i] - a[i - 1], h2 = a[i + 1] - a[i];
    return -h2 / (h1 * (h1 + h2)) * f[at(i - 1)] + (h2 - h1) / (h1 * h2) * f[k] +
           h1 / (h2 * (h1 + h2)) * f[at(i + 1)];
  }
  if (R) {
    const double h1 = a[i + 1] - a[i];
    if (ok(i + 2)) {
      const double h2 = a[i + 2] - a[i + 1];
      return -(2 * h1 + h2) / (h1 * (h1 + h2)) * f[k] + (h1 + h2) / (h1 * h2) * f[at(i + 1)] -
             h1 / (h2 * (h1 + h2)) * f[at(i + 2)];
    }
    return (f[at(i + 1)] - f[k]) / h1;
  }
  if (L) {
    const double h1 = a[i] - a[i - 1];
    if (ok(i - 2)) {
      const double h2 = a[i - 1] - a[i - 2];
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
  for (int k = 0; k < size(); ++k)
    if (active[k]) g[k] = Vec2(derivative(f, active, k, 0), derivative(f, active, k, 1));
}

int FreeSurfaceGrid::mask(const Vec2& centre, const std::vector<std::array<Vec3, 2>>& wl,
                          double margin, std::vector<char>& active) const {
  active.assign(size(), 1);
  if (wl.empty()) return size();
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& s : wl)
    for (const Vec3& p : s) {
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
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
      for (const auto& s : wl) {
        const Vec2 a = s[0].head<2>(), b = s[1].head<2>();
        if ((a.y() > p.y()) != (b.y() > p.y())) {
          const double xc = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
          if (xc > p.x()) ++crossings;
        }
        const Vec2 ab = b - a;
        const double L2 = ab.squaredNorm();
        const double u = L2 > 0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
        dmin = std::min(dmin, (a + u * ab - p).norm());
      }
      out = (crossings % 2 == 0) && dmin > reach;
    }
    active[k] = out ? 1 : 0;
    count += active[k];
  }
  return count;
}

}  // namespace bs::bim
