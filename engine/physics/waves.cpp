// Linear Airy waves, one or many components; see waves.hpp and docs/physics.md "Waves".
#include "physics/waves.hpp"

#include <algorithm>
#include <stdexcept>

namespace bs {

Waves::Waves(const WaveSpec& s) {
  g_ = s.gravity;
  depth_ = s.depth;
  omega_ = 2 * kPi * s.frequency_hz;
  dir_ = Vec2(std::cos(s.direction_rad), std::sin(s.direction_rad));
  const double g = g_ > 0 ? g_ : 9.81;
  k_ = solve_dispersion(omega_, g, depth_);
  ramp_time_ = s.ramp_periods * period();
  irregular_ = !s.components.empty();
  if (s.group.on && !irregular_) {
    const double T = period(), Tr = std::max(ramp_time_, T), top = 1 + s.group.overshoot;
    double t = 0;
    auto change = [&](double len, double from, double to) {
      envelope_.push_back({t, t + len, from, to});
      t += len;
    };
    change(Tr, 0, top);
    t += s.group.leading * T;
    change(T, top, 1);
    if (s.group.steady > 0) {
      t += s.group.steady * T;
      change(T, 1, top);
      t += s.group.trailing * T;
      change(Tr, top, 0);
    }
  }
  if (!irregular_) {
    amplitude_ = s.enabled ? s.amplitude : 0.0;
    if (amplitude_ > 0) {
      WaveComponent c;
      c.amplitude = amplitude_;
      c.omega = omega_;
      c.k = k_;
      c.dir = dir_;
      c.group_speed = group_speed();
      comps_.push_back(c);
    }
    return;
  }
  if (!s.enabled) return;
  double m0 = 0;
  for (const auto& cs : s.components) {
    if (!(cs.amplitude > 0)) continue;
    WaveComponent c;
    c.amplitude = cs.amplitude;
    c.omega = 2 * kPi * cs.frequency_hz;
    c.k = solve_dispersion(c.omega, g, depth_);
    c.phase = cs.phase;
    c.dir = Vec2(std::cos(cs.direction_rad), std::sin(cs.direction_rad));
    c.bandwidth_hz = cs.bandwidth_hz;
    c.group_speed = group_speed(c.omega, c.k, depth_);
    comps_.push_back(c);
    m0 += 0.5 * c.amplitude * c.amplitude;
  }
  amplitude_ = 2 * std::sqrt(m0);  // Hs / 2 = 2 sqrt(m0)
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

double Waves::group_speed(double omega, double k, double depth) {
  double c = omega / k;
  if (!std::isfinite(depth)) return 0.5 * c;
  double kh2 = 2 * k * depth;
  return 0.5 * c * (1 + (kh2 > 700 ? 0.0 : kh2 / std::sinh(kh2)));
}

double Waves::group_speed() const {
  return group_speed(omega_, k_, depth_);
}

double Waves::power_per_metre(double rho) const {
  if (!irregular_) return 0.5 * rho * g_ * amplitude_ * amplitude_ * group_speed();
  double p = 0;
  for (const auto& c : comps_) p += 0.5 * rho * g_ * c.amplitude * c.amplitude * c.group_speed;
  return p;
}

double Waves::stokes_drift(double z) const {
  auto one = [&](double a, double w, double k) {
    const double a2 = a * a;
    if (deep()) return w * k * a2 * std::exp(2 * k * z);
    const double sh = std::sinh(k * depth_);
    return w * k * a2 * std::cosh(2 * k * (z + depth_)) / (2 * sh * sh);
  };
  if (!irregular_) return one(amplitude_, omega_, k_);
  double u = 0;
  for (const auto& c : comps_) u += one(c.amplitude, c.omega, c.k) * c.dir.dot(dir_);
  return u;
}

double Waves::moment(int n) const {
  double m = 0;
  for (const auto& c : comps_) m += 0.5 * c.amplitude * c.amplitude * std::pow(c.frequency_hz(), n);
  return m;
}

double Waves::envelope(double t, int derivative) const {
  double level = 0;
  for (const Change& c : envelope_) {
    if (t >= c.t1) {
      level = c.to;
      continue;
    }
    if (t <= c.t0) break;
    const double len = c.t1 - c.t0, u = (t - c.t0) / len, d = c.to - c.from;
    if (derivative == 0) return c.from + d * u * u * u * (10 - 15 * u + 6 * u * u);
    if (derivative == 1) return d / len * 30 * u * u * (1 - 2 * u + u * u);
    return d / (len * len) * (60 * u - 180 * u * u + 120 * u * u * u);
  }
  return derivative == 0 ? level : 0.0;
}

double Waves::ramp(double t) const {
  if (!envelope_.empty()) return envelope(t, 0);
  if (ramp_time_ <= 0 || t >= ramp_time_) return 1.0;
  if (t <= 0) return 0.0;
  return 0.5 * (1 - std::cos(kPi * t / ramp_time_));
}

double Waves::ramp_dot(double t) const {
  if (!envelope_.empty()) return envelope(t, 1);
  if (ramp_time_ <= 0 || t >= ramp_time_ || t <= 0) return 0.0;
  return 0.5 * kPi / ramp_time_ * std::sin(kPi * t / ramp_time_);
}

double Waves::ramp_ddot(double t) const {
  if (!envelope_.empty()) return envelope(t, 2);
  if (ramp_time_ <= 0 || t >= ramp_time_ || t <= 0) return 0.0;
  double w = kPi / ramp_time_;
  return 0.5 * w * w * std::cos(w * t);
}

namespace {
// Depth profile Z(z) = cosh k(z+h) / cosh kh (deep: e^{kz}) and its z-derivative.
void profile(double k, double depth, double z, double& Z, double& Zp) {
  if (!std::isfinite(depth)) {
    Z = std::exp(k * z);
    Zp = k * Z;
    return;
  }
  // cosh k(z+h)/cosh kh and k sinh k(z+h)/cosh kh written with decaying exponentials.
  double e1 = std::exp(k * z), e2 = std::exp(-k * (z + 2 * depth)),
         den = 1 + std::exp(-2 * k * depth);
  Z = (e1 + e2) / den;
  Zp = k * (e1 - e2) / den;
}

double component_phase(const WaveComponent& c, double x, double y, double t) {
  double th = c.k * (c.dir.x() * x + c.dir.y() * y) - c.omega * t;
  if (c.phase != 0) th += c.phase;
  return th;
}
}  // namespace

WaveSurface Waves::component_surface(const WaveComponent& c, double x, double y, double t) const {
  WaveSurface s;
  double th = component_phase(c, x, y, t), cs = std::cos(th), sn = std::sin(th);
  double r = ramp(t), rd = ramp_dot(t);
  s.eta = c.amplitude * r * cs;
  s.eta_t = c.amplitude * (rd * cs + c.omega * r * sn);
  s.grad = -c.amplitude * r * c.k * sn * c.dir;
  return s;
}

WaveSurface Waves::surface(double x, double y, double t) const {
  if (comps_.empty()) return WaveSurface{};
  WaveSurface s = component_surface(comps_[0], x, y, t);
  for (size_t i = 1; i < comps_.size(); ++i) {
    const WaveSurface o = component_surface(comps_[i], x, y, t);
    s.eta += o.eta;
    s.eta_t += o.eta_t;
    s.grad += o.grad;
  }
  return s;
}

double Waves::elevation(double x, double y, double t) const {
  if (comps_.empty()) return 0.0;
  const double r = ramp(t);
  double e = comps_[0].amplitude * r * std::cos(component_phase(comps_[0], x, y, t));
  for (size_t i = 1; i < comps_.size(); ++i)
    e += comps_[i].amplitude * r * std::cos(component_phase(comps_[i], x, y, t));
  return e;
}

WavePoint Waves::component_at(const WaveComponent& cp, const Vec3& p, double t) const {
  WavePoint w;
  double th = component_phase(cp, p.x(), p.y(), t), c = std::cos(th), sn = std::sin(th);
  double r = ramp(t), rd = ramp_dot(t), rdd = ramp_ddot(t);
  double Z, Zp;
  profile(cp.k, depth_, p.z(), Z, Zp);
  double c0 = g_ * cp.amplitude / cp.omega;
  double kx = cp.k * cp.dir.x(), ky = cp.k * cp.dir.y(), wv = cp.omega;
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
  w.hess(2, 2) = A * cp.k * cp.k * Z * sn;
  w.phi_zz = w.hess(2, 2);
  return w;
}

WavePoint Waves::at(const Vec3& p, double t) const {
  if (comps_.empty()) return WavePoint{};
  WavePoint w = component_at(comps_[0], p, t);
  for (size_t i = 1; i < comps_.size(); ++i) {
    const WavePoint o = component_at(comps_[i], p, t);
    w.phi += o.phi;
    w.phi_t += o.phi_t;
    w.phi_tt += o.phi_tt;
    w.vel += o.vel;
    w.vel_t += o.vel_t;
    w.hess += o.hess;
    w.phi_zz += o.phi_zz;
  }
  return w;
}

}  // namespace bs
