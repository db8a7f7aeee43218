// Linear (Airy) regular incident waves, deep or finite depth, with a smooth start ramp.
// Potential, elevation and every derivative later models need (docs/physics.md, "Waves").
// Checked against: dispersion relation identities and finite differences (tests/physics).
#pragma once

#include "core/types.hpp"

namespace bs {

struct WaveSpec {
  bool enabled = true;
  double frequency_hz = 0.9;
  double amplitude = 0.032;
  double direction_rad = 0.0;
  double ramp_periods = 3.0;
  double gravity = 9.81;
  double depth = INFINITY;  // metres, or +inf for deep water
};

// Everything about the incident field at one point and time.
struct WavePoint {
  double phi = 0;             // velocity potential
  double phi_t = 0;           // d phi / dt
  double phi_tt = 0;          // d2 phi / dt2
  Vec3 vel = Vec3::Zero();    // grad phi
  Vec3 vel_t = Vec3::Zero();  // d(grad phi)/dt (local acceleration)
  Mat3 hess = Mat3::Zero();   // grad grad phi (symmetric, trace 0)
  double phi_zz = 0;          // d2 phi / dz2 (= hess(2,2))
};

struct WaveSurface {
  double eta = 0;            // elevation
  double eta_t = 0;          // d eta / dt
  Vec2 grad = Vec2::Zero();  // (d eta/dx, d eta/dy)
};

class Waves {
 public:
  Waves() = default;
  explicit Waves(const WaveSpec& spec);

  bool enabled() const { return amplitude_ > 0; }
  double omega() const { return omega_; }
  double k() const { return k_; }
  double amplitude() const { return amplitude_; }
  double period() const { return 2 * kPi / omega_; }
  double wavelength() const { return 2 * kPi / k_; }
  double phase_speed() const { return omega_ / k_; }
  double group_speed() const;
  double depth() const { return depth_; }
  bool deep() const { return !std::isfinite(depth_); }
  Vec2 direction() const { return dir_; }
  double gravity() const { return g_; }
  double ramp_time() const { return ramp_time_; }
  // Mean power flux per metre of crest, 1/2 rho g a^2 c_g.
  double power_per_metre(double rho) const;
  // Stokes drift speed at mean depth z (eq. 5.1; finite-depth form when depth is finite).
  double stokes_drift(double z = 0.0) const;

  double ramp(double t) const;
  double ramp_dot(double t) const;
  double ramp_ddot(double t) const;
  double phase(double x, double y, double t) const {
    return k_ * (dir_.x() * x + dir_.y() * y) - omega_ * t;
  }

  WaveSurface surface(double x, double y, double t) const;
  double elevation(double x, double y, double t) const;
  WavePoint at(const Vec3& p, double t) const;
  // Linear dynamic pressure -rho phi_t.
  double dynamic_pressure(const Vec3& p, double t, double rho) const {
    return -rho * at(p, t).phi_t;
  }

  // Wave number from the dispersion relation w^2 = g k tanh(k h) (Newton iteration).
  static double solve_dispersion(double omega, double g, double depth);

 private:
  // Depth profile Z(z) = cosh k(z+h) / cosh kh (deep: e^{kz}) and its z-derivative.
  void profile(double z, double& Z, double& Zp) const;

  double amplitude_ = 0, omega_ = 1, k_ = 1, depth_ = INFINITY, g_ = 9.81;
  double ramp_time_ = 0;
  Vec2 dir_ = Vec2(1, 0);
};

}  // namespace bs
