// 7-DOF mass matrix and bias terms; see dynamics.hpp and docs/physics.md "Dynamics".
#include "physics/dynamics.hpp"

namespace bs {

Dynamics::Dynamics(const Model& model) : model_(&model) {
  M_ = model.hull.mass;
  has_pendulum_ = model.pendulum.enabled && model.pendulum.mass > 0;
  m_ = has_pendulum_ ? model.pendulum.mass : 0.0;
  g_ = model.gravity;
  rg_ = model.hull.cg;
  // Parallel-axis theorem: inertia about the body origin.
  I_o_ = model.hull.inertia_cg + M_ * (rg_.dot(rg_) * Mat3::Identity() - rg_ * rg_.transpose());
  m_rb_.setZero();
  m_rb_.topLeftCorner<3, 3>() = M_ * Mat3::Identity();
  m_rb_.topRightCorner<3, 3>() = -M_ * skew(rg_);
  m_rb_.bottomLeftCorner<3, 3>() = M_ * skew(rg_);
  m_rb_.bottomRightCorner<3, 3>() = I_o_;
}

Eigen::Matrix<double, 3, 7> Dynamics::pendulum_jacobian(double eta7) const {
  Eigen::Matrix<double, 3, 7> J;
  Vec3 r = model_->pendulum.position(eta7);
  J.leftCols<3>() = Mat3::Identity();
  J.middleCols<3>(3) = -skew(r);
  J.col(6) = model_->pendulum.d_position(eta7);
  return J;
}

void Dynamics::terms(double eta7, const Vec7& nu, Mat7& M, Vec7& h) const {
  const Vec3 v = nu.head<3>(), w = nu.segment<3>(3);
  const double ed = nu(6);
  M.setZero();
  h.setZero();
  M.topLeftCorner<6, 6>() = m_rb_;
  // Hull: Newton-Euler about the origin in the body frame.
  h.head<3>() = M_ * (w.cross(v) + w.cross(w.cross(rg_)));
  h.segment<3>(3) = w.cross(I_o_ * w) + M_ * rg_.cross(w.cross(v));
  if (!has_pendulum_) {
    M(6, 6) = 1.0;  // eta7 decoupled and unforced
    return;
  }
  const auto J = pendulum_jacobian(eta7);
  const Vec3 r = model_->pendulum.position(eta7);
  const Vec3 rp = model_->pendulum.d_position(eta7);
  const Vec3 rpp = -(r - model_->pendulum.pivot);  // d2 r_m / d eta7^2
  const Vec3 V = J * nu;                           // body-frame velocity of the mass
  // Inertial acceleration of the mass, body components: J nudot + a_bias.
  const Vec3 a_bias = w.cross(rp * ed) + rpp * ed * ed + w.cross(V);
  M += m_ * J.transpose() * J;
  h += m_ * J.transpose() * a_bias;
}

Vec7 Dynamics::gravity(const Mat3& R, double eta7) const {
  Vec7 Q = Vec7::Zero();
  const Vec3 gb = R.transpose() * Vec3(0, 0, -g_);
  Q.head<3>() = M_ * gb;
  Q.segment<3>(3) = rg_.cross(M_ * gb);
  if (has_pendulum_) Q += pendulum_jacobian(eta7).transpose() * (m_ * gb);
  return Q;
}

double Dynamics::kinetic_energy(double eta7, const Vec7& nu) const {
  Mat7 M;
  Vec7 h;
  terms(eta7, nu, M, h);
  if (!has_pendulum_) M(6, 6) = 0.0;
  return 0.5 * nu.dot(M * nu);
}

double Dynamics::potential_energy(const Vec3& X, const Mat3& R, double eta7) const {
  double e = M_ * g_ * (X + R * rg_).z();
  if (has_pendulum_) e += m_ * g_ * (X + R * model_->pendulum.position(eta7)).z();
  return e;
}

Vec3 Dynamics::linear_momentum(const Mat3& R, double eta7, const Vec7& nu) const {
  const Vec3 v = nu.head<3>(), w = nu.segment<3>(3);
  Vec3 p = M_ * (v + w.cross(rg_));
  if (has_pendulum_) p += m_ * pendulum_jacobian(eta7) * nu;
  return R * p;
}

Vec3 Dynamics::angular_momentum(const Vec3& X, const Mat3& R, double eta7, const Vec7& nu) const {
  const Vec3 v = nu.head<3>(), w = nu.segment<3>(3);
  // Hull: H = x_G x M xdot_G + R I_G w  (inertial components).
  const Vec3 xg = X + R * rg_;
  Vec3 H = xg.cross(R * (M_ * (v + w.cross(rg_)))) + R * (model_->hull.inertia_cg * w);
  if (has_pendulum_) {
    const Vec3 xm = X + R * model_->pendulum.position(eta7);
    H += xm.cross(R * (m_ * (pendulum_jacobian(eta7) * nu)));
  }
  return H;
}

}  // namespace bs
