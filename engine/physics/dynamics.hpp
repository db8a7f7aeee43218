// Coupled 7-DOF equations of motion of Ch. 3: hull in 6 DOF (body frame, about the body origin)
// plus a point-mass pendulum on a massless arm in a plane fixed to the hull.
//   M(eta7) nudot + h(nu, eta7) = Q,   nu = (u, v, w, p, q, r, eta7_dot)
// derived by the principle of virtual power (Kane) from the velocity of the pendulum mass
//   V_m = v + w x r_m + r_m' eta7_dot   (docs/physics.md "Dynamics").
// Checked against: an independent Lagrange formulation in Euler angles (tests/physics).
#pragma once

#include "core/types.hpp"
#include "physics/model.hpp"

namespace bs {

class Dynamics {
 public:
  explicit Dynamics(const Model& model);

  // Hull rigid-body mass matrix about the body origin (Fossen M_RB).
  const Mat6& hull_mass() const { return m_rb_; }
  bool has_pendulum() const { return has_pendulum_; }

  // Mass matrix and bias (Coriolis/centripetal) at pendulum angle eta7 and velocities nu.
  void terms(double eta7, const Vec7& nu, Mat7& M, Vec7& h) const;
  // Generalized gravity force for orientation R (body -> inertial).
  Vec7 gravity(const Mat3& R, double eta7) const;

  // Energies and momenta (inertial) of hull + pendulum; z_origin is the body origin height.
  double kinetic_energy(double eta7, const Vec7& nu) const;
  double potential_energy(const Vec3& X, const Mat3& R, double eta7) const;
  Vec3 linear_momentum(const Mat3& R, double eta7, const Vec7& nu) const;
  Vec3 angular_momentum(const Vec3& X, const Mat3& R, double eta7, const Vec7& nu) const;

  // Jacobian J (3x7) mapping nu to the body-frame velocity of the pendulum mass.
  Eigen::Matrix<double, 3, 7> pendulum_jacobian(double eta7) const;

 private:
  const Model* model_;
  double M_, m_, g_;
  Vec3 rg_;
  Mat3 I_o_;
  Mat6 m_rb_;
  bool has_pendulum_;
};

}  // namespace bs
