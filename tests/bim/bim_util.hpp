// Shared helpers of the BIM tests: the deep-water linear Cauchy-Poisson solution for an
// axisymmetric initial hump (independent oracle, evaluated by quadrature here).
#pragma once

#include <cmath>

namespace bs::test {

// eta(r, t) for eta(r, 0) = A exp(-r^2 / s^2), phi(., 0) = 0, deep water:
//   eta = A s^2 / 2  int_0^inf k exp(-k^2 s^2 / 4) J0(k r) cos(sqrt(g k) t) dk.
inline double cauchy_poisson(double r, double t, double A, double s, double g) {
  const double kmax = 14.0 / s;
  const int n = 6000;  // Simpson panels
  const double h = kmax / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double k = i * h;
    const double f = k * std::exp(-k * k * s * s / 4) * std::cyl_bessel_j(0.0, k * r) *
                     std::cos(std::sqrt(g * k) * t);
    sum += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
  }
  return A * s * s / 2 * sum * h / 3;
}

}  // namespace bs::test
