// The slow mean of a signal as the hydro models keep it in their state: a critically damped
// second-order low-pass tau m1' = x - m1, tau m2' = m1 - m2, its two stages at y + i1 and y + i2.
// Returns m2 and, when ydot is given, writes both stages' derivatives (froude-krylov's mean
// velocity and slow position, cummins' slow position; docs/physics.md "Froude-Krylov model").
#pragma once

#include <Eigen/Core>

namespace bs::hydro {

template <int N>
Eigen::Matrix<double, N, 1> low_pass2(const double* y, double* ydot, int i1, int i2,
                                      const Eigen::Matrix<double, N, 1>& x, double tau) {
  using V = Eigen::Matrix<double, N, 1>;
  const V m2 = Eigen::Map<const V>(y + i2);
  if (ydot) {
    const V m1 = Eigen::Map<const V>(y + i1);
    Eigen::Map<V>(ydot + i1) = (x - m1) / tau;
    Eigen::Map<V>(ydot + i2) = (m1 - m2) / tau;
  }
  return m2;
}

}  // namespace bs::hydro
