// Hess-Smith constant-strength source panel influence; see hess_smith.hpp.
#include "hydro/hess_smith.hpp"

#include <algorithm>
#include <vector>

namespace bs::hydro {

Influence source_panel_exact(const Vec3* v, int n, const geom::PanelGeom& g, const Vec3& x_in) {
  Influence out;
  const Vec3& nn = g.normal;
  Vec3 x = x_in;
  double z = (x - g.centroid).dot(nn);
  // On the panel plane: take the limit from the +n side.
  const double eps = 1e-10 * g.diameter;
  if (std::abs(z) < eps) {
    x += (eps - z) * nn;
    z = eps;
  }
  constexpr int kMax = 64;
  Vec3 Rs[kMax];
  double rs[kMax];
  std::vector<Vec3> Rv;
  std::vector<double> rv;
  Vec3* R = Rs;
  double* r = rs;
  if (n > kMax) {  // large polygons (mesh n-gons): heap buffers
    Rv.resize(n);
    rv.resize(n);
    R = Rv.data();
    r = rv.data();
  }
  const int m = n;
  for (int k = 0; k < m; ++k) {
    R[k] = v[k] - x;
    r[k] = R[k].norm();
  }
  double sum_dl = 0;
  Vec3 sum_ml = Vec3::Zero();
  for (int k = 0; k < m; ++k) {
    const int j = (k + 1) % m;
    Vec3 e = v[j] - v[k];
    double d = e.norm();
    if (d <= 0) continue;
    Vec3 mk = e.cross(nn) / d;  // outward in-plane edge normal
    double s = r[k] + r[j];
    double den = std::max(s - d, 1e-14 * d);
    double L = std::log((s + d) / den);
    sum_dl += R[k].dot(mk) * L;
    sum_ml += mk * L;
  }
  // Signed solid angle (Van Oosterom & Strackee) over the fan about vertex 0.
  double omega = 0;
  for (int k = 1; k + 1 < m; ++k) {
    const Vec3 &a = R[0], &b = R[k], &c = R[k + 1];
    double num = a.dot(b.cross(c));
    double den = r[0] * r[k] * r[k + 1] + a.dot(b) * r[k + 1] + a.dot(c) * r[k] + b.dot(c) * r[0];
    omega -= 2 * std::atan2(num, den);
  }
  out.phi = sum_dl - z * omega;
  out.grad = -sum_ml - omega * nn;
  return out;
}

Influence source_panel(const Vec3* v, int n, const geom::PanelGeom& g, const Vec3& x,
                       double far_factor) {
  Vec3 d = x - g.centroid;
  double r2 = d.squaredNorm();
  if (far_factor > 0 && r2 > far_factor * far_factor * g.diameter * g.diameter) {
    double r = std::sqrt(r2);
    return {g.area / r, -g.area * d / (r2 * r)};
  }
  return source_panel_exact(v, n, g, x);
}

}  // namespace bs::hydro
