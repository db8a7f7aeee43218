// The "prescribed" hydro model's imposed motion; see basic_models.hpp.
#include "physics/basic_models.hpp"

namespace bs {

PrescribedModel::PrescribedModel(const Model& m)
    : waves_(m.waves), x0_(m.init_position), lag_(m.pitch_phase_lag) {}

PrescribedMotion PrescribedModel::prescribed(double t) const {
  PrescribedMotion pm;
  const Vec2 d = waves_.direction();
  const double r = waves_.ramp(t), rd = waves_.ramp_dot(t), rdd = waves_.ramp_ddot(t);
  // f = r g  =>  f' = r' g + r g',  f'' = r'' g + 2 r' g' + r g''.
  auto ramped = [&](double g, double gd, double gdd, double& f, double& fd, double& fdd) {
    f = r * g;
    fd = rd * g + r * gd;
    fdd = rdd * g + 2 * rd * gd + r * gdd;
  };
  double xi = 0, xid = 0, xidd = 0, ze = 0, zed = 0, zedd = 0, p = 0, pd = 0, pdd = 0;
  // One component: surge along d: xi = -a hfac sin th; heave: zeta = a cos th (RAO 1, in phase);
  // pitch (about n = z x d): follower pitch k a sin th, lagged by lag. More components: the sum
  // of each one's motion projected on the mean direction d (a planar follower in the mean wave
  // direction; docs/physics.md "Prescribed hull motion").
  const auto& comps = waves_.components();
  for (size_t i = 0; i < comps.size(); ++i) {
    const WaveComponent& c = comps[i];
    const double a = c.amplitude, k = c.k, w = c.omega;
    double th = k * (c.dir.x() * x0_.x() + c.dir.y() * x0_.y()) - w * t;  // th_t = -w
    if (c.phase != 0) th += c.phase;
    const double s = std::sin(th), cs = std::cos(th);
    // Horizontal orbit semi-axis over vertical one: coth(kh) (1 in deep water).
    const double hfac = waves_.deep() ? 1.0 : 1.0 / std::tanh(k * waves_.depth());
    double f[9];
    ramped(-a * hfac * s, a * hfac * w * cs, a * hfac * w * w * s, f[0], f[1], f[2]);
    ramped(a * cs, a * w * s, -a * w * w * cs, f[3], f[4], f[5]);
    const double sl = std::sin(th + lag_), cl = std::cos(th + lag_);
    ramped(k * a * sl, -k * a * w * cl, -k * a * w * w * sl, f[6], f[7], f[8]);
    if (comps.size() == 1) {
      xi = f[0], xid = f[1], xidd = f[2], ze = f[3], zed = f[4], zedd = f[5];
      p = f[6], pd = f[7], pdd = f[8];
      break;
    }
    const double proj = c.dir.dot(d);
    xi += proj * f[0], xid += proj * f[1], xidd += proj * f[2];
    ze += f[3], zed += f[4], zedd += f[5];
    p += proj * f[6], pd += proj * f[7], pdd += proj * f[8];
  }

  Vec3 dir(d.x(), d.y(), 0.0), n(-d.y(), d.x(), 0.0);
  pm.position = x0_ + xi * dir + Vec3(0, 0, ze);
  pm.orientation = Quat(Eigen::AngleAxisd(p, n));
  Mat3 R = pm.orientation.toRotationMatrix();
  Vec3 Xd = xid * dir + Vec3(0, 0, zed), Xdd = xidd * dir + Vec3(0, 0, zedd);
  pm.w = pd * n;  // n is the rotation axis: the same in body and inertial frames
  pm.w_dot = pdd * n;
  pm.v = R.transpose() * Xd;
  pm.v_dot = R.transpose() * Xdd - pm.w.cross(pm.v);
  return pm;
}

}  // namespace bs
