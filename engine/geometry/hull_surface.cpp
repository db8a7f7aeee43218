// Procedural hemisphere + cylinder + deck surface; see hull_surface.hpp.
#include "geometry/hull_surface.hpp"

#include <algorithm>

namespace bs::geom {

SurfaceMesh HullSurface::triangles() const {
  SurfaceMesh m;
  m.vertices = vertices;
  for (const auto& f : faces)
    for (size_t i = 1; i + 1 < f.size(); ++i) m.triangles.push_back({f[0], f[i], f[i + 1]});
  return m;
}

// Volume of the solid of revolution of the profile polyline (rho_i, z_i) between consecutive
// points (sum of cone frusta).
static double revolved_volume(const std::vector<std::pair<double, double>>& p, size_t n) {
  double v = 0;
  for (size_t i = 0; i + 1 < n; ++i) {
    const double a = p[i].first, b = p[i + 1].first, h = p[i + 1].second - p[i].second;
    v += kPi * h / 3.0 * (a * a + a * b + b * b);
  }
  return v;
}

HullSurface make_hemisphere_hull(double R, double freeboard, int radial, int vertical,
                                 HullFit fit) {
  HullSurface h;
  radial = std::max(radial, 3);
  vertical = std::max(vertical, 1);
  // Ring profile from keel (polar angle pi) up: (rho, z) pairs. Index 0 is the keel point.
  std::vector<std::pair<double, double>> profile;
  double dtheta = 0.5 * kPi / vertical;
  for (int i = 0; i <= vertical; ++i) {
    double a = kPi - i * dtheta;  // polar angle from +z
    profile.push_back({R * std::sin(a), R * std::cos(a)});
  }
  profile[0] = {0.0, -R};
  profile.back() = {R, 0.0};
  if (fit == HullFit::EqualVolume && vertical > 1) {
    // Scale the interior points and the keel radially by s so the frusta hold 2/3 pi R^3.
    const std::vector<std::pair<double, double>> base = profile;
    const double target = 2.0 / 3.0 * kPi * R * R * R;
    auto vol = [&](double s) {
      for (int i = 0; i < vertical; ++i) profile[i] = {s * base[i].first, s * base[i].second};
      return revolved_volume(profile, vertical + 1);
    };
    double lo = 1.0, hi = 1.5;
    for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
      const double mid = 0.5 * (lo + hi);
      (vol(mid) < target ? lo : hi) = mid;
    }
    vol(0.5 * (lo + hi));
  }
  double band = R * dtheta;
  int ncyl = freeboard > 0 ? std::max(1, static_cast<int>(std::lround(freeboard / band))) : 0;
  for (int i = 1; i <= ncyl; ++i) profile.push_back({R, freeboard * i / ncyl});
  int ndeck = freeboard > 0 ? std::max(1, static_cast<int>(std::lround(R / band))) : 0;
  for (int i = 1; i < ndeck; ++i) profile.push_back({R * (1.0 - double(i) / ndeck), freeboard});
  bool closed_top = ndeck > 0;
  if (!closed_top) {
    // Open hemisphere (no freeboard): close it with a flat lid at the equator.
    for (int i = 1; i < vertical; ++i) profile.push_back({R * (1.0 - double(i) / vertical), 0.0});
  }

  // Ring polygons with the area of their circles (EqualVolume).
  const double fh = fit == HullFit::EqualVolume
                        ? std::sqrt(2 * kPi / (radial * std::sin(2 * kPi / radial)))
                        : 1.0;
  // Vertices: keel pole, then `radial` points per ring, then the top pole.
  h.vertices.push_back(Vec3(0, 0, profile[0].second));
  const int nring = static_cast<int>(profile.size()) - 1;  // rings 1..nring
  for (int r = 1; r <= nring; ++r)
    for (int j = 0; j < radial; ++j) {
      double phi = 2 * kPi * j / radial;
      h.vertices.push_back(Vec3(fh * profile[r].first * std::cos(phi),
                                fh * profile[r].first * std::sin(phi), profile[r].second));
    }
  double ztop = closed_top ? freeboard : 0.0;
  h.vertices.push_back(Vec3(0, 0, ztop));
  const int top = static_cast<int>(h.vertices.size()) - 1;
  auto idx = [&](int ring, int j) {
    return 1 + (ring - 1) * radial + ((j % radial) + radial) % radial;
  };

  // Keel triangles: outward normal points down (-z), so go clockwise seen from above.
  for (int j = 0; j < radial; ++j) h.faces.push_back({0, idx(1, j + 1), idx(1, j)});
  for (int r = 1; r < nring; ++r)
    for (int j = 0; j < radial; ++j)
      h.faces.push_back({idx(r, j), idx(r, j + 1), idx(r + 1, j + 1), idx(r + 1, j)});
  for (int j = 0; j < radial; ++j) h.faces.push_back({idx(nring, j), idx(nring, j + 1), top});
  return h;
}

}  // namespace bs::geom
