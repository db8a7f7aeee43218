// Time integration of the BIM free surface for a body whose motion is prescribed (forced
// radiation, fixed-body diffraction, the free surface alone): AB4 with an RK4 start (Sec. 4.3),
// the loads recorded at every grid time, and the Fourier fit used by the `radiation` and
// `diffraction` commands. The coupled model integrates the same state inside bs::Simulation.
// Checked against: the integrator's order on y' = i w y (tests/bim/test_forced) and, through
// the commands, Hulme (1982) and the Haskind relation (tests/bim).
#pragma once

#include <functional>
#include <vector>

#include "bim/weak_scatterer.hpp"

namespace bs::bim {

// Prescribed motion: pose, velocities and accelerations (inertial) at time t.
struct ForcedState {
  BodyState body;
  Vec6 accel = Vec6::Zero();  // (d V/dt, d W/dt), inertial
};
using Motion = std::function<ForcedState(double t)>;

class ForcedRun {
 public:
  ForcedRun(WeakScatterer& bim, Motion motion, double dt);
  // One step from time() to time() + dt. The loads at the starting time are returned by
  // loads() afterwards (evaluated on the way).
  void step();
  double time() const { return t_; }
  const VecX& state() const { return y_; }
  VecX& state() { return y_; }
  const BimLoads& loads() const { return loads_; }  // at the start of the last step
  double loads_time() const { return t_loads_; }
  const ForcedState& motion_at_loads() const { return m_loads_; }

 private:
  VecX f(double t, const VecX& y, BimLoads* loads, ForcedState* ms);
  WeakScatterer& bim_;
  Motion motion_;
  double dt_, t_ = 0, t_loads_ = 0;
  VecX y_;
  std::vector<VecX> hist_;  // newest last
  BimLoads loads_;
  ForcedState m_loads_;
};

// Trapezoidal mean of f(t) over its samples (whole periods, samples at both ends); 0 for fewer
// than two samples.
double window_mean(const std::vector<double>& t, const std::vector<double>& f);

// Least-squares fit of f(t) = c0 + a cos(w t) + b sin(w t) to samples; returns (a, b).
Vec2 fourier_fit(const std::vector<double>& t, const std::vector<double>& f, double omega);

// Smooth start ramp r = 10 s^3 - 15 s^4 + 6 s^5, s = t / T: 0 at t <= 0, 1 for t >= T,
// continuous with two derivatives.
double start_ramp(double t, double T, double* rd = nullptr, double* rdd = nullptr);

}  // namespace bs::bim
