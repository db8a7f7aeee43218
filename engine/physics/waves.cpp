// Linear Airy waves; see waves.hpp and docs/physics.md "Waves".
#include "physics/waves.hpp"

#include <stdexcept>

namespace bs {

Waves::Waves(const WaveSpec& s) {
  g_ = s.gravity;
  depth_ = s.depth;
  omega_ = 2 * kPi * s.frequency_hz;
  amplitude_ = s.enabled ? s.amplitude : 0.0;
  dir_ = Vec2(std::cos(s.direction_rad), std::sin(s.direction_rad));
  k_ = solve_dispersion(omega_, g_ > 0 ? g_ : 9.81, depth_);
  ramp_time_ = s.ramp_periods * period();
}

double Waves::solve_dispersion(double omega, double g, double depth) {
  double kd = omega * omega / g;
  if (!std::isfinite(depth)) return kd;
  double k = std::max(kd, omega / std::sqrt(g * depth));
  for (int i = 0; i < 100; ++i) {
    double th = std::tanh(k * depth);
    double f = g * k * th - omega * omega;
    double fp = g * th + g * k * depth * (1 - th * th);
    double dk = f / fp;
    k -= dk;
    if (std::abs(dk) < 1e-15 * k) break;
  }
  return k;
}

double Waves::group_speed() const {
  double c = omega_ / k_;
  if (deep()) return 0.5 * c;
  double kh2 = 2 * k_ * depth_;
  return 0.5 * c * (1 + (kh2 > 700 ? 0.0 : kh2 / std::sinh(kh2)));
}

double Waves::power_per_metre(double rho) const {
  return 0.5 * rho * g_ * amplitude_ * amplitude_ * group_speed();
}

double Waves::stokes_drift(double z) const {
  double a2 = amplitude_ * amplitude_;
  if (deep()) return omega_ * k_ * a2 * std::exp(2 * k_ * z);
  double sh = std::sinh(k_ * depth_);
  return omega_ * k_ * a2 * std::cosh(2 * k_ * (z + depth_)) / (2 * sh * sh);
}

double Waves::ramp(double t) const {
  if (ramp_time_ <= 0 || t >= ramp_time_) return 1.0;
  if (t <= 0) return 0.0;
  return 0.5 * (1 - std::cos(kPi * t / ramp_time_));
}

double Waves::ramp_dot(double t) const {
  if (ramp_time_ <= 0 || t >= ramp_time_ || t <= 0) return 0.0;
  return 0.5 * kPi / ramp_time_ * std::sin(kPi * t / ramp_time_);
}

double Waves::ramp_ddot(double t) const {
  if (ramp_time_ <= 0 || t >= ramp_time_ || t <= 0) return 0.0;
  double w = kPi / ramp_time_;
  return 0.5 * w * w * std::cos(w * t);
}

void Waves::profile(double z, double& Z, double& Zp) const {
  if (deep()) {
    Z = std::exp(k_ * z);
    Zp = k_ * Z;
    return;
  }
  // cosh k(z+h)/cosh kh and k sinh k(z+h)/cosh kh written with decaying exponentials.
  double e1 = std::exp(k_ * z), e2 = std::exp(-k_ * (z + 2 * depth_)),
         den = 1 + std::exp(-2 * k_ * depth_);
  Z = (e1 + e2) / den;
  Zp = k_ * (e1 - e2) / den;
}

WaveSurface Waves::surface(double x, double y, double t) const {
  WaveSurface s;
  if (amplitude_ == 0) return s;
  double th = phase(x, y, t), c = std::cos(th), sn = std::sin(th);
  double r = ramp(t), rd = ramp_dot(t);
  s.eta = amplitude_ * r * c;
  s.eta_t = amplitude_ * (rd * c + omega_ * r * sn);
  s.grad = -amplitude_ * r * k_ * sn * dir_;
  return s;
}

double Waves::elevation(double x, double y, double t) const {
  if (amplitude_ == 0) return 0.0;
  return amplitude_ * ramp(t) * std::cos(phase(x, y, t));
}

WavePoint Waves::at(const Vec3& p, double t) const {
  WavePoint w;
  if (amplitude_ == 0) return w;
  double th = phase(p.x(), p.y(), t), c = std::cos(th), sn = std::sin(th);
  double r = ramp(t), rd = ramp_dot(t), rdd = ramp_ddot(t);
  double Z, Zp;
  profile(p.z(), Z, Zp);
  double c0 = g_ * amplitude_ / omega_;
  double kx = k_ * dir_.x(), ky = k_ * dir_.y(), wv = omega_;
  // phi = c0 r Z sin(th), th_t = -w
  w.phi = c0 * r * Z * sn;
  w.phi_t = c0 * Z * (rd * sn - wv * r * c);
  w.phi_tt = c0 * Z * (rdd * sn - 2 * wv * rd * c - wv * wv * r * sn);
  w.vel = Vec3(c0 * r * Z * kx * c, c0 * r * Z * ky * c, c0 * r * Zp * sn);
  // d/dt of (Z k cos th) = Z k (rd cos th + r w sin th)
  w.vel_t = Vec3(c0 * Z * kx * (rd * c + wv * r * sn), c0 * Z * ky * (rd * c + wv * r * sn),
                 c0 * Zp * (rd * sn - wv * r * c));
  double A = c0 * r;
  w.hess(0, 0) = -A * Z * kx * kx * sn;
  w.hess(1, 1) = -A * Z * ky * ky * sn;
  w.hess(0, 1) = w.hess(1, 0) = -A * Z * kx * ky * sn;
  w.hess(0, 2) = w.hess(2, 0) = A * Zp * kx * c;
  w.hess(1, 2) = w.hess(2, 1) = A * Zp * ky * c;
  w.hess(2, 2) = A * k_ * k_ * Z * sn;
  w.phi_zz = w.hess(2, 2);
  return w;
}

}  // namespace bs
