// Linear (Airy) incident waves, deep or finite depth, with a smooth start ramp: one regular wave
// or a sum of components (irregular and directional seas, physics/sea_state.hpp builds them).
// Potential, elevation and every derivative later models need (docs/physics.md, "Waves").
// A field of one component at phase 0 is evaluated with exactly the arithmetic of the regular
// wave, so regular-wave runs are the same bit for bit whichever way they are described.
// Checked against: dispersion relation identities and finite differences (tests/physics).
#pragma once

#include <vector>

#include "core/types.hpp"

namespace bs {

// One component as given: frequency, amplitude, phase and direction of travel.
struct WaveComponentSpec {
  double frequency_hz = 0.9;
  double amplitude = 0;      // m
  double phase = 0;          // rad: eta_i = a_i cos(k_i d_i . x - w_i t + phase_i)
  double direction_rad = 0;  // from +x toward +y
  double bandwidth_hz = 0;   // frequency interval the component stands for (0: a line)
};

// A wave group at a fixed place (waves.type = "group", Sec. 5.7's tank runs): the regular wave's
// envelope rises over the ramp to 1 + overshoot, holds it for `leading` periods, settles to 1
// over one period, holds the steady amplitude for `steady` periods (0: to the end of the run),
// then rises again to 1 + overshoot over one period, holds it for `trailing` periods and falls
// to 0 over the ramp. Every change is a quintic smoothstep (two continuous derivatives). The
// envelope is a function of time only, as the start ramp is: the group as it passes the buoy's
// mean position, not a travelling packet.
struct WaveGroup {
  bool on = false;
  double overshoot = 0.15, leading = 2, steady = 0, trailing = 2;
};

struct WaveSpec {
  bool enabled = true;
  WaveGroup group;  // a regular wave with a group envelope instead of the start ramp
  // Regular wave (used when `components` is empty).
  double frequency_hz = 0.9;
  double amplitude = 0.032;
  double direction_rad = 0.0;
  // Irregular sea: the components; frequency_hz is then the reference (peak) frequency of the
  // ramp, the time step and the BIM grid, amplitude the reference amplitude (Hs / 2) and
  // direction_rad the mean direction.
  std::vector<WaveComponentSpec> components;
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

// One component as evaluated: everything derived from the spec once.
struct WaveComponent {
  double amplitude = 0, omega = 1, k = 1, phase = 0;
  Vec2 dir = Vec2(1, 0);
  double bandwidth_hz = 0;
  double group_speed = 0;
  double frequency_hz() const { return omega / (2 * kPi); }
};

class Waves {
 public:
  Waves() = default;
  explicit Waves(const WaveSpec& spec);

  bool enabled() const { return amplitude_ > 0; }
  // Reference wave: the regular wave, or for an irregular sea its peak frequency, Hs / 2 and the
  // mean direction (ramp, time step, drift direction, summary).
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
  // The components summed (one for a regular wave; none when the waves are off).
  const std::vector<WaveComponent>& components() const { return comps_; }
  bool irregular() const { return irregular_; }
  // Mean power flux per metre of crest, sum of 1/2 rho g a_i^2 c_g,i.
  double power_per_metre(double rho) const;
  // Stokes drift speed at mean depth z along the mean direction (eq. 5.1 per component;
  // finite-depth form when depth is finite).
  double stokes_drift(double z = 0.0) const;
  // Spectral moments m_n = sum a_i^2 / 2 f_i^n of the components (f in Hz).
  double moment(int n) const;

  // The start ramp (or a wave group's envelope) and its time derivatives.
  double ramp(double t) const;
  double ramp_dot(double t) const;
  double ramp_ddot(double t) const;
  bool group() const { return !envelope_.empty(); }
  // Phase of the reference wave (the regular wave's phase; basic models of one wave).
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
  // Group speed of a wave of frequency omega and wave number k in water of depth h.
  static double group_speed(double omega, double k, double depth);

 private:
  WavePoint component_at(const WaveComponent& c, const Vec3& p, double t) const;
  WaveSurface component_surface(const WaveComponent& c, double x, double y, double t) const;

  double amplitude_ = 0, omega_ = 1, k_ = 1, depth_ = INFINITY, g_ = 9.81;
  double ramp_time_ = 0;
  // The envelope's changes (start, end, level before, level after), for a wave group.
  struct Change {
    double t0, t1, from, to;
  };
  std::vector<Change> envelope_;
  double envelope(double t, int derivative) const;
  Vec2 dir_ = Vec2(1, 0);
  std::vector<WaveComponent> comps_;
  bool irregular_ = false;
};

}  // namespace bs
