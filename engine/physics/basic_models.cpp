// The "prescribed" hydro model's imposed motion; see basic_models.hpp.
#include "physics/basic_models.hpp"

namespace bs {

PrescribedModel::PrescribedModel(const Model& m)
    : waves_(m.waves), x0_(m.init_position), lag_(m.pitch_phase_lag) {}

PrescribedMotion PrescribedModel::prescribed(double t) const {
  PrescribedMotion pm;
  const double a = waves_.amplitude(), k = waves_.k(), w = waves_.omega();
  const Vec2 d = waves_.direction();
  const double th = waves_.phase(x0_.x(), x0_.y(), t);  // th_t = -w
  const double s = std::sin(th), c = std::cos(th);
  const double r = waves_.ramp(t), rd = waves_.ramp_dot(t), rdd = waves_.ramp_ddot(t);
  // Horizontal orbit semi-axis over vertical one: coth(kh) (1 in deep water).
  const double hfac = waves_.deep() ? 1.0 : 1.0 / std::tanh(k * waves_.depth());
  // f = r g  =>  f' = r' g + r g',  f'' = r'' g + 2 r' g' + r g''.
  auto ramped = [&](double g, double gd, double gdd, double& f, double& fd, double& fdd) {
    f = r * g;
    fd = rd * g + r * gd;
    fdd = rdd * g + 2 * rd * gd + r * gdd;
  };
  // Surge along d: xi = -a hfac sin th; heave: zeta = a cos th (RAO 1, in phase).
  double xi, xid, xidd, ze, zed, zedd, p, pd, pdd;
  ramped(-a * hfac * s, a * hfac * w * c, a * hfac * w * w * s, xi, xid, xidd);
  ramped(a * c, a * w * s, -a * w * w * c, ze, zed, zedd);
  // Pitch (about n = z x d): follower pitch k a sin th, lagged by lag.
  const double sl = std::sin(th + lag_), cl = std::cos(th + lag_);
  ramped(k * a * sl, -k * a * w * cl, -k * a * w * w * sl, p, pd, pdd);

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
