// The time steppers of the coupled system, free of what they integrate (the Simulation hands them
// a derivative function): Adams-Bashforth 4 from the last four derivatives and classical RK4.
// docs/physics.md "Time integration".
#pragma once

#include <vector>

#include "core/types.hpp"

namespace bs {

// y + h/24 (55 f_n - 59 f_{n-1} + 37 f_{n-2} - 9 f_{n-3}); H holds f oldest first, f_n last.
inline VecX ab4_step(const VecX& y, double h, const std::vector<VecX>& H) {
  const size_t n = H.size();
  return y + h / 24.0 * (55.0 * H[n - 1] - 59.0 * H[n - 2] + 37.0 * H[n - 3] - 9.0 * H[n - 4]);
}

// One classical RK4 step of y' = f(t, y); f(t, y) returns the derivative. k1: f(t, y) when the
// caller has it (then f is called three times), else null.
template <class F>
VecX rk4_step(F&& f, double t, const VecX& y, double h, const VecX* k1_known = nullptr) {
  const VecX k1 = k1_known ? *k1_known : f(t, y);
  VecX y2 = y + 0.5 * h * k1;
  const VecX k2 = f(t + 0.5 * h, y2);
  VecX y3 = y + 0.5 * h * k2;
  const VecX k3 = f(t + 0.5 * h, y3);
  VecX y4 = y + h * k3;
  const VecX k4 = f(t + h, y4);
  return y + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
}

// Illinois regula falsi for the first zero of an event function g over (0, b]: g(0) = ga > 0,
// g(b) = gb < 0. probe(c) advances to c and returns g there. Stops when the bracket is below
// `xtol` or |g| below `gtol`; returns the last probe position (where g <= 0 or ~0).
template <class Probe>
double locate_event(Probe&& probe, double ga, double b, double gb, double xtol, double gtol) {
  double a = 0, fa = ga, fb = gb, c = b;
  int side = 0;
  for (int it = 0; it < 40; ++it) {
    c = (a * fb - b * fa) / (fb - fa);
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    const double fc = probe(c);
    if (fc < 0) {
      b = c;
      fb = fc;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = c;
      fa = fc;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
    if (b - a < xtol || std::abs(fc) < gtol) break;
  }
  return c;
}

}  // namespace bs
