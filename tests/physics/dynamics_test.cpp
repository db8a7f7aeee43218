// Tests of engine/physics/dynamics + simulation in vacuum:
//  - conservation of energy, linear and angular momentum (no PTO, no load, no gravity);
//  - the Sec. 3.5 case (pitch moment cos 5.2 t) against an independent second formulation:
//    Lagrange's equations in inertial coordinates (X, 3-2-1 Euler angles, eta7), with the mass
//    matrix assembled from inertial position Jacobians and its derivatives by central
//    differences, integrated with RK4 at a small step.
#include "physics/dynamics.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "physics/simulation.hpp"
#include "test_util.hpp"

using namespace bs;
using namespace bs::test;

namespace {

// --------------------------------------------------------------------------- the oracle
// q = (X, Y, Z, roll, pitch, yaw, eta7). Everything in inertial components.
struct LagrangeOracle {
  double M, m, g;
  Vec3 rg, pivot;
  Mat3 Ig, plane;
  double arm;
  Vec3 moment_amp;
  double w_load;

  static Mat3 Rx(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
  static Mat3 Ry(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
  static Mat3 Rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

  Vec3 rm(double e) const { return pivot + arm * plane * Vec3(std::cos(e), std::sin(e), 0); }
  Vec3 rm_d(double e) const { return arm * plane * Vec3(-std::sin(e), std::cos(e), 0); }

  // Jacobians of the CG position, the pendulum mass position and the inertial angular
  // velocity with respect to q (analytic derivatives of R = Rz Ry Rx).
  void jacobians(const VecX& q, Eigen::Matrix<double, 3, 7>& JG, Eigen::Matrix<double, 3, 7>& Jm,
                 Eigen::Matrix<double, 3, 7>& Jw, Mat3& R) const {
    const double ph = q(3), th = q(4), ps = q(5), e = q(6);
    const Mat3 A = Rz(ps), B = Ry(th), C = Rx(ph);
    R = A * B * C;
    const Mat3 dR_ph = A * B * skew(Vec3::UnitX()) * C;
    const Mat3 dR_th = A * skew(Vec3::UnitY()) * B * C;
    const Mat3 dR_ps = skew(Vec3::UnitZ()) * A * B * C;
    JG.setZero();
    Jm.setZero();
    Jw.setZero();
    JG.leftCols<3>() = Mat3::Identity();
    Jm.leftCols<3>() = Mat3::Identity();
    const Vec3 r = rm(e);
    JG.col(3) = dR_ph * rg;
    JG.col(4) = dR_th * rg;
    JG.col(5) = dR_ps * rg;
    Jm.col(3) = dR_ph * r;
    Jm.col(4) = dR_th * r;
    Jm.col(5) = dR_ps * r;
    Jm.col(6) = R * rm_d(e);
    // omega = yawdot z + pitchdot (Rz y) + rolldot (Rz Ry x)
    Jw.col(3) = A * B * Vec3::UnitX();
    Jw.col(4) = A * Vec3::UnitY();
    Jw.col(5) = Vec3::UnitZ();
  }

  Mat7 mass(const VecX& q) const {
    Eigen::Matrix<double, 3, 7> JG, Jm, Jw;
    Mat3 R;
    jacobians(q, JG, Jm, Jw, R);
    const Mat3 I = R * Ig * R.transpose();
    return M * JG.transpose() * JG + Jw.transpose() * I * Jw + m * Jm.transpose() * Jm;
  }

  // qddot from Lagrange: M qdd = Q + dT/dq - Mdot qd.
  VecX accel(double t, const VecX& q, const VecX& qd) const {
    const double h = 1e-6;
    Mat7 Mq = mass(q);
    Mat7 Mdot = Mat7::Zero();
    VecX dTdq(7);
    for (int k = 0; k < 7; ++k) {
      VecX qp = q, qm = q;
      qp(k) += h;
      qm(k) -= h;
      const Mat7 dM = (mass(qp) - mass(qm)) / (2 * h);
      Mdot += dM * qd(k);
      dTdq(k) = 0.5 * qd.dot(dM * qd);
    }
    Eigen::Matrix<double, 3, 7> JG, Jm, Jw;
    Mat3 R;
    jacobians(q, JG, Jm, Jw, R);
    VecX Q = -(M * g * JG.row(2).transpose() + m * g * Jm.row(2).transpose());
    const Vec3 moment = R * (moment_amp * std::cos(w_load * t));  // body-frame moment
    Q += Jw.transpose() * moment;
    return Mq.ldlt().solve(Q + dTdq - Mdot * qd);
  }

  void rk4(double t, VecX& q, VecX& qd, double h) const {
    auto f = [&](double tt, const VecX& a, const VecX& b, VecX& da, VecX& db) {
      da = b;
      db = accel(tt, a, b);
    };
    VecX k1q, k1v, k2q, k2v, k3q, k3v, k4q, k4v;
    f(t, q, qd, k1q, k1v);
    f(t + h / 2, q + h / 2 * k1q, qd + h / 2 * k1v, k2q, k2v);
    f(t + h / 2, q + h / 2 * k2q, qd + h / 2 * k2v, k3q, k3v);
    f(t + h, q + h * k3q, qd + h * k3v, k4q, k4v);
    q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
};

double wrap(double a) {
  return std::remainder(a, 2 * kPi);
}

}  // namespace

TEST(Dynamics, MassMatrixSymmetricPositiveDefinite) {
  auto m = model_of(scenario("case1-pendulum-1kg.toml"));
  Dynamics d(*m);
  Mat7 M;
  Vec7 h;
  Vec7 nu;
  nu << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6, 2.0;
  for (double e : {0.0, 0.7, 2.0, -3.0}) {
    d.terms(e, nu, M, h);
    EXPECT_LT((M - M.transpose()).norm(), 1e-14);
    EXPECT_GT(M.ldlt().vectorD().minCoeff(), 0.0);
    // Power identity: nu . h equals dT/dt at zero acceleration only through the pendulum
    // angle; the gyroscopic part of the hull (w x I w) must do no work.
    Vec6 nu6 = nu.head<6>();
    Vec6 hull_bias;
    const Vec3 v = nu6.head<3>(), w = nu6.tail<3>();
    hull_bias << m->hull.mass * (w.cross(v) + w.cross(w.cross(m->hull.cg))),
        w.cross(d.hull_mass().bottomRightCorner<3, 3>() * w) +
            m->hull.mass * m->hull.cg.cross(w.cross(v));
    EXPECT_NEAR(nu6.dot(hull_bias), 0.0, 1e-12);
  }
}

TEST(Dynamics, VacuumConservesEnergyAndMomentum) {
  Scenario p = scenario("vacuum-pitch-moment.toml");
  p.set("environment.gravity", 0.0);
  p.set("external.moment", std::vector<double>{0, 0, 0});
  p.set("initial.velocity", std::vector<double>{0.2, -0.1, 0.05});
  p.set("initial.angular_velocity", std::vector<double>{0.3, -0.4, 0.8});
  p.set("pendulum.initial_rate", 3.0);
  p.set("pendulum.plane_angle_deg", 20.0);
  p.set("solver.duration", 20.0);
  auto model = model_of(p);
  Simulation sim(model);
  const Dynamics& d = sim.dynamics();
  auto invariants = [&](const VecX& y, double& E, Vec3& P, Vec3& H) {
    using L = StateLayout;
    const Quat q(y[L::Q], y[L::Q + 1], y[L::Q + 2], y[L::Q + 3]);
    const Mat3 R = q.normalized().toRotationMatrix();
    Vec7 nu;
    nu << y.segment<3>(L::V), y.segment<3>(L::W), y[L::ETA_DOT];
    E = sim.mechanical_energy(y);
    P = d.linear_momentum(R, y[L::ETA], nu);
    H = d.angular_momentum(y.segment<3>(L::X), R, y[L::ETA], nu);
  };
  double E0, E1;
  Vec3 P0, P1, H0, H1;
  invariants(sim.state().y, E0, P0, H0);
  sim.advance_to(20.0, 0, nullptr);
  invariants(sim.state().y, E1, P1, H1);
  const double dE = std::abs(E1 - E0) / E0, dP = (P1 - P0).norm() / P0.norm(),
               dH = (H1 - H0).norm() / H0.norm();
  std::printf("vacuum 20 s, dt = %g: relative drift energy %.3e, momentum %.3e, angular %.3e\n",
              sim.dt(), dE, dP, dH);
  EXPECT_LT(dE, 1e-8);
  EXPECT_LT(dP, 1e-10);
  EXPECT_LT(dH, 1e-8);
}

TEST(Dynamics, GravityFreeFallKeepsEnergy) {
  Scenario p = scenario("vacuum-pitch-moment.toml");
  p.set("external.moment", std::vector<double>{0, 0, 0});
  p.set("initial.angular_velocity", std::vector<double>{0.5, 0.2, -0.3});
  p.set("pendulum.initial_rate", 2.0);
  p.set("solver.duration", 5.0);
  auto model = model_of(p);
  Simulation sim(model);
  const double E0 = sim.mechanical_energy(sim.state().y);
  sim.advance_to(5.0, 0, nullptr);
  const double E1 = sim.mechanical_energy(sim.state().y);
  // Potential energy falls by ~ M g^2 t^2 / 2 = 3.9e5 J: compare with the kinetic scale.
  EXPECT_LT(std::abs(E1 - E0), 1e-6 * 0.5 * model->total_mass() * std::pow(9.81 * 5.0, 2));
}

TEST(Dynamics, Sec35PitchMomentAgreesWithLagrangeOracle) {
  Scenario p = scenario("vacuum-pitch-moment.toml");
  p.set("pendulum.initial_angle", 0.3);  // off the symmetry plane: all 7 DOF couple
  auto model = model_of(p);
  Simulation sim(model);
  const Model& m = *model;
  LagrangeOracle o{m.hull.mass,       m.pendulum.mass,   m.gravity,        m.hull.cg,
                   m.pendulum.pivot,  m.hull.inertia_cg, m.pendulum.plane, m.pendulum.arm,
                   m.external.moment, m.external.omega};
  VecX q = VecX::Zero(7), qd = VecX::Zero(7);
  q(6) = m.pendulum.initial_angle;
  const double h = 0.001;
  double max_eta = 0, max_ang = 0, t = 0;
  double peak_pitch = 0, eta_range = 0;
  for (int k = 1; k <= 20000; ++k) {
    o.rk4(t, q, qd, h);
    t = k * h;
    if (k % 100 == 0) {
      sim.advance_to(t, 0, nullptr);
      const Sample s = sim.sample_at(t);
      max_eta = std::max(max_eta, std::abs(s.eta7 - q(6)));
      for (int a = 0; a < 3; ++a)
        max_ang = std::max(max_ang, std::abs(wrap(s.euler(a) - q(3 + a))));
      peak_pitch = std::max(peak_pitch, std::abs(q(4)));
      eta_range = std::max(eta_range, std::abs(q(6) - m.pendulum.initial_angle));
    }
  }
  std::printf(
      "Sec 3.5 vs Lagrange oracle over 20 s: max |d eta7| = %.3e rad, max |d euler| = "
      "%.3e rad (peak pitch %.3f rad, eta7 excursion %.3f rad)\n",
      max_eta, max_ang, peak_pitch, eta_range);
  EXPECT_GT(peak_pitch, 0.05);  // the case actually moves
  EXPECT_GT(eta_range, 0.01);
  EXPECT_LT(max_eta, 1e-4);
  EXPECT_LT(max_ang, 1e-4);
}

TEST(Dynamics, Ab4AndRk4Agree) {
  Scenario p = scenario("vacuum-pitch-moment.toml");
  p.set("solver.duration", 5.0);
  Sample a, b;
  for (const char* integ : {"ab4", "rk4"}) {
    p.set("solver.integrator", std::string(integ));
    Simulation sim(model_of(p));
    sim.advance_to(5.0, 0, nullptr);
    (std::string(integ) == "ab4" ? a : b) = sim.sample_at(5.0);
  }
  EXPECT_NEAR(a.eta7, b.eta7, 1e-7);
  EXPECT_NEAR(a.euler.y(), b.euler.y(), 1e-7);
}
