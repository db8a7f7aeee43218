"""The independent formulation of the 7-DOF check (Sec. 3.5, section 2 of the report), a port
of the oracle of tests/physics/dynamics_test.cpp: Lagrange's equations in inertial coordinates
q = (X, Y, Z, roll, pitch, yaw, eta7) with 3-2-1 Euler angles (R = Rz(yaw) Ry(pitch) Rx(roll)),
the mass matrix from the position Jacobians of the hull CG and the pendulum point mass and the
angular-velocity Jacobian, dM/dq by central differences, M qdd = Q + dT/dq - Mdot qd, RK4. It
shares nothing with buoyscope's body-frame quaternion formulation but the parameters (numpy
only)."""
import numpy as np


def rot(axis, a):
    """The rotation matrices (..., 3, 3) about body axis 0, 1 or 2 by the angles a."""
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    m = {0: [[o, z, z], [z, c, -s], [z, s, c]], 1: [[c, z, s], [z, o, z], [-s, z, c]],
         2: [[c, -s, z], [s, c, z], [z, z, o]]}[axis]
    return np.stack([np.stack(r, -1) for r in m], -2)


def skew(v):
    """The cross-product matrix of v."""
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]], float)


class LagrangeOracle:
    def __init__(self, hull_mass, mass, g, cg, pivot, inertia_cg, plane, arm, moment, omega):
        self.M, self.m, self.g, self.arm, self.omega = hull_mass, mass, g, arm, omega
        self.rg, self.pivot, self.moment = (np.asarray(v, float) for v in (cg, pivot, moment))
        self.Ig, self.plane = np.asarray(inertia_cg, float), np.asarray(plane, float)

    def jacobians(self, q):
        """For a batch q (n, 7): the Jacobians (n, 3, 7) of the CG, the pendulum mass and the
        inertial angular velocity, and R (n, 3, 3)."""
        n = q.shape[0]
        A, B, C = rot(2, q[:, 5]), rot(1, q[:, 4]), rot(0, q[:, 3])
        AB = A @ B
        R = AB @ C
        dR = [AB @ skew([1, 0, 0]) @ C, A @ skew([0, 1, 0]) @ B @ C, skew([0, 0, 1]) @ R]
        e = q[:, 6]
        r = self.pivot + self.arm * np.stack([np.cos(e), np.sin(e), np.zeros(n)], -1) @ self.plane.T
        r_e = self.arm * np.stack([-np.sin(e), np.cos(e), np.zeros(n)], -1) @ self.plane.T
        JG, Jm, Jw = np.zeros((n, 3, 7)), np.zeros((n, 3, 7)), np.zeros((n, 3, 7))
        JG[:, :, :3] = Jm[:, :, :3] = np.eye(3)
        for k in range(3):
            JG[:, :, 3 + k] = dR[k] @ self.rg
            Jm[:, :, 3 + k] = np.einsum("nij,nj->ni", dR[k], r)
        Jm[:, :, 6] = np.einsum("nij,nj->ni", R, r_e)
        Jw[:, :, 3] = AB[:, :, 0]  # omega = yaw' z + pitch' (Rz y) + roll' (Rz Ry x)
        Jw[:, :, 4] = A[:, :, 1]
        Jw[:, 2, 5] = 1.0
        return JG, Jm, Jw, R

    def mass(self, q):
        JG, Jm, Jw, R = self.jacobians(q)
        T = lambda a: np.swapaxes(a, 1, 2)  # noqa: E731
        I = R @ self.Ig @ T(R)
        return self.M * T(JG) @ JG + T(Jw) @ I @ Jw + self.m * T(Jm) @ Jm, (JG, Jm, Jw, R)

    def accel(self, t, q, qd, h=1e-6):
        qs = np.repeat(q[None], 15, axis=0)
        qs[1:8] += h * np.eye(7)
        qs[8:] -= h * np.eye(7)
        Ms, (JG, Jm, Jw, R) = self.mass(qs)
        dM = (Ms[1:8] - Ms[8:]) / (2 * h)  # dM / dq_k
        Mdot = np.einsum("kij,k->ij", dM, qd)
        dTdq = 0.5 * np.einsum("i,kij,j->k", qd, dM, qd)
        Q = -(self.M * self.g * JG[0, 2] + self.m * self.g * Jm[0, 2])
        Q = Q + Jw[0].T @ (R[0] @ (self.moment * np.cos(self.omega * t)))  # body-frame moment
        return np.linalg.solve(Ms[0], Q + dTdq - Mdot @ qd)

    def run(self, q0, t_end, h, every):
        """RK4 at step h from rest at q0; returns the times and q every `every` steps."""
        q, qd = np.array(q0, float), np.zeros(7)
        ts, qs = [0.0], [q.copy()]
        for k in range(int(round(t_end / h))):
            t = k * h
            a1 = self.accel(t, q, qd)
            a2 = self.accel(t + h / 2, q + h / 2 * qd, qd + h / 2 * a1)
            a3 = self.accel(t + h / 2, q + h / 2 * (qd + h / 2 * a1), qd + h / 2 * a2)
            a4 = self.accel(t + h, q + h * (qd + h / 2 * a2), qd + h * a3)
            q = q + h * qd + h * h / 6 * (a1 + a2 + a3)
            qd = qd + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
            if (k + 1) % every == 0:
                ts.append((k + 1) * h)
                qs.append(q.copy())
        return np.array(ts), np.array(qs)
