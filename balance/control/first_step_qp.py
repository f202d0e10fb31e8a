"""`FirstStepQp`: the reduced MPC's 1 kHz first-step problem, built in closed form.

The same problem as :func:`~balance.control.reduced_cqp_mpc.build_first_step_problem` (x = z[0],
the later resultants W[1..N-1] held at the plan), without forming the prediction (8.22). With
Q_zeta the same at every step and W[0] = G (T z + F0) the only variable input, the tracking cost
is a 6 x 6 quadratic in W[0]:

    d_zeta = B_0 W[0] + e,   B_0[i] = ((i - 1) T^2 Phi_b M_cc^-1; T M_cc^-1)   (i = 1..N)
    P = (G T)^T M_6 (G T) + T^T Q_u T,   M_6 = B_0^T Q_zeta B_0
      = N T^2 M^-1 Q_v M^-1 + T^4 sum (i - 1)^2 M^-1 Phi_b^T Q_p Phi_b M^-1
    q = (G T)^T B_0^T Q_zeta e + T^T Q_u (F0 - F_def)

with Phi_b = blkdiag(I, Phi') and e the predicted deviation with W = (G F0, plan), rolled out
from (8.21) by two cumulative sums (velocities, then poses). The contact rows are constant (the
supports' reductions in contact axes); T, F0 and the torque rows (8.27) are refilled from the
rotations and J' each step.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from balance.control.cqp_mpc import CqpMpcProblem, SupportWrenchBasis, unit_rows
from balance.control.locked_inertia_model import inverse3
from balance.control.support_reduction import SupportReduction

__all__ = ["FirstStepQp"]


class FirstStepQp:
    """Build first-step problems for fixed supports, weights, horizon and period.

    Args:
        reductions: the supports' reduced coordinates (contact axes).
        q_u: diagonal of Q_u for one step (6 psi,).
        q_zeta: diagonal of Q_zeta for one step (12,), the same at every step.
        horizon: N. period: T [s]. gravity: |g| [m/s^2].
        tau_max: the torque limits of (8.27) (n,) [N·m].
    """

    def __init__(self, reductions: Sequence[SupportReduction], *, q_u: np.ndarray,
                 q_zeta: np.ndarray, horizon: int, period: float, gravity: float,
                 tau_max: np.ndarray) -> None:
        self.reductions = tuple(reductions)
        self.q_u = np.asarray(q_u, float)
        self.q_zeta = np.asarray(q_zeta, float)
        self.horizon, self.period, self.gravity = int(horizon), float(period), float(gravity)
        self.tau_max = np.asarray(tau_max, float)
        sizes = [r.size for r in self.reductions]
        self.columns = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
        self.k = int(self.columns[-1])
        psi = len(self.reductions)
        contact = np.zeros((sum(r.a.shape[0] for r in self.reductions), self.k))
        row = 0
        for i, red in enumerate(self.reductions):
            contact[row:row + red.a.shape[0], self.columns[i]:self.columns[i + 1]] = red.a
            row += red.a.shape[0]
        self.contact_a, self.contact_b = unit_rows(
            contact, np.concatenate([r.b for r in self.reductions]))
        self._has_offset = any(np.any(r.offset) for r in self.reductions)
        self._null_basis = np.zeros((6 * psi, self.k))  # blkdiag(N_i)
        for i, red in enumerate(self.reductions):
            self._null_basis[6 * i:6 * i + 6, self.columns[i]:self.columns[i + 1]] = red.basis
        self._null_offset = np.concatenate([r.offset for r in self.reductions])
        self._rotation = np.zeros((6 * psi, 6 * psi))  # blkdiag(R_1, R_1, ..., R_psi, R_psi)
        rows, cols = self._rotation.strides
        self._rotation_blocks = np.lib.stride_tricks.as_strided(
            self._rotation, shape=(psi, 2, 3, 3),
            strides=(6 * (rows + cols), 3 * (rows + cols), rows, cols), writeable=True)
        self._psi = psi
        steps = np.arange(self.horizon, dtype=float)  # i - 1 for i = 1..N
        self._lag = steps[:, None, None]
        self._lag_sq = float(np.sum(steps**2))
        self._lag_col = steps[:, None]
        self._gravity_rate = np.zeros(6)
        self._gravity_rate[2] = -self.gravity
        self._labels = (("contacts@0",) * contact.shape[0]
                        + ("tau_max",) * (2 * self.tau_max.shape[0]))
        r = contact.shape[0]
        self._a_mask = np.ones((r + 2 * self.tau_max.shape[0], self.k), dtype=bool)
        self._a_mask[:r] = self.contact_a != 0.0
        self._scale = 1.0 / float(np.min(self.q_u))

    def basis(self, rotations: np.ndarray) -> SupportWrenchBasis:
        """Return F = T z + F0 at the supports' rotations R_i (psi, 3, 3), world axes.

        T = blkdiag(R_i, R_i, ...) blkdiag(N_i): the rotations written into one strided view
        of the block-diagonal buffer, then one product.
        """
        self._rotation_blocks[:] = rotations[:, None]
        return SupportWrenchBasis(self._rotation @ self._null_basis,
                                  self._rotation @ self._null_offset if self._has_offset
                                  else np.zeros(6 * self._psi), self.contact_a, self.contact_b)

    def build(self, *, inertia: np.ndarray, phi_map: np.ndarray, zeta: np.ndarray,
              zeta_target: np.ndarray, wrench_map: np.ndarray, rotations: np.ndarray,
              default: np.ndarray, joint_jacobian: np.ndarray, plan: np.ndarray
              ) -> CqpMpcProblem:
        """Return the first-step problem (layout "first-step", x = z[0] (k,)).

        Args:
            inertia: M_cc (6, 6), world axes about the CoM.
            phi_map: Phi' (3, 3).
            zeta: zeta[l] (12,).
            zeta_target: zeta_d (N, 12) of steps l+1..l+N.
            wrench_map: G (6, 6 psi).
            rotations: R_i (psi, 3, 3), contact to world.
            default: F_def of step l (6 psi,), world axes.
            joint_jacobian: J' (6 psi, n).
            plan: W[1..N-1] (N - 1, 6) at the CoM, world axes.
        """
        n, t = self.horizon, self.period
        basis = self.basis(rotations)
        gt = wrench_map @ basis.transform  # (6, k)
        m_inv = np.zeros((6, 6))  # M_cc = blkdiag(m I, I_c)
        m_inv[:3, :3] = np.eye(3) / inertia[0, 0]
        m_inv[3:, 3:] = inverse3(inertia[3:, 3:])
        # rates: T Phi_b M^-1 (6, 6), Phi_b = blkdiag(I, Phi')
        pose_gain = t * m_inv
        pose_gain[3:] = phi_map @ pose_gain[3:]
        b0 = np.empty((n, 12, 6))
        b0[:, :6] = self._lag * (t * pose_gain)
        b0[:, 6:] = t * m_inv
        # roll-out of (8.21) with W = (G F0, plan): velocities, then poses
        inputs = np.empty((n, 6))
        inputs[0] = wrench_map @ basis.offset
        inputs[1:] = plan
        velocity = np.empty((n + 1, 6))
        velocity[0] = zeta[6:]
        np.cumsum(t * (inputs @ m_inv + self._gravity_rate), axis=0, out=velocity[1:])
        velocity[1:] += zeta[6:]
        rate = t * velocity[:-1]
        rate[:, 3:] = rate[:, 3:] @ phi_map.T
        e = np.empty((n, 12))
        np.cumsum(rate, axis=0, out=e[:, :6])
        e[:, :6] += zeta[:6]
        e[:, 6:] = velocity[1:]
        e -= zeta_target
        q_pose, q_vel = self.q_zeta[:6], self.q_zeta[6:]
        m6 = (n * t * t) * (m_inv * q_vel) @ m_inv \
            + (self._lag_sq * t * t) * pose_gain.T @ (q_pose[:, None] * pose_gain)
        g_e = (t * m_inv) @ (q_vel * e[:, 6:].sum(axis=0)) \
            + (t * pose_gain.T) @ (q_pose * (self._lag_col * e[:, :6]).sum(axis=0))
        qt = basis.transform * self.q_u[:, None]
        p = gt.T @ m6 @ gt + basis.transform.T @ qt
        q = gt.T @ g_e + (basis.offset - default) @ qt
        # |-J'^T (T z + F0)| <= tau_max, unit rows (as torque_rows)
        torque = joint_jacobian.T @ basis.transform
        tau0 = joint_jacobian.T @ basis.offset
        norms = np.sqrt(np.einsum("ij,ij->i", torque, torque))
        norms[norms == 0.0] = 1.0
        r, nt = self.contact_a.shape[0], torque.shape[0]
        a = np.empty((r + 2 * nt, self.k))
        a[:r] = self.contact_a
        np.divide(torque, norms[:, None], out=a[r + nt:])
        np.negative(a[r + nt:], out=a[r:r + nt])
        b = np.empty(r + 2 * nt)
        b[:r] = self.contact_b
        b[r:r + nt] = (self.tau_max + tau0) / norms
        b[r + nt:] = (self.tau_max - tau0) / norms
        s = np.zeros((6 * n, self.k))
        s[:6] = gt
        w0 = inputs.reshape(-1)
        b_x = b0.reshape(12 * n, 6) @ gt
        return CqpMpcProblem(p * self._scale, q * self._scale, a, b, self._a_mask, 0, basis,
                             "first-step", (b_x, e.reshape(-1)),
                             np.asarray(zeta_target, float).reshape(-1), (s, w0), self._scale,
                             self._labels)
