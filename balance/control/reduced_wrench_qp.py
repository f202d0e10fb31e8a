"""`ReducedWrenchQp`: the cQP (6.9)-(6.14) in reduced variables, refilled in place each step.

The same problem as :func:`balance.control.wrench_qp.build_wrench_qp`, written on
x = (z_1, ..., z_psi_sup, F_int) with each support wrench in its own contact axes and its
equalities substituted (:class:`SupportReduction`):

    F = T x + F0,   T = blkdiag(R^_1 N_1, ..., R^_sup N_sup, I),  F0 = (R^_i o_i; 0),

R^_i = blkdiag(R_i, R_i) (contact to world). Then, with G = Ad^T and H = G T,

    P = H^T Q_c H + T^T Q T,   q = H^T Q_c (G F0 - w) + T^T Q (F0 - F_ref)          (6.9)-(6.12)
    A_i N_i z_i <= b_i - A_i o_i  (constant in contact axes)                         (6.13)
    -tau_max <= -J'^T F = -(B x + c) <= tau_max,  B = J'^T T, c = J'^T F0             (6.14)

with Q = blkdiag(Q_sup, Q_int) and F_ref = (F_sup^def; -F_int^cpl).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from balance.control.support_reduction import SupportReduction

__all__ = ["ReducedWrenchQp"]


class ReducedWrenchQp:
    """Preallocated data of the reduced cQP; :meth:`update` refills it from one step's state.

    Attributes (after :meth:`update`):
        p: (nx, nx) symmetric; q: (nx,).
        contact_a: (r, nx) block diagonal, constant; contact_b: (r,), constant.
        torque_map: B (n, nx); torque_offset: c (n,), so tau = -(B x + c) [N·m].
        transform: T (6 psi, nx); offset: F0 (6 psi,) [N, N·m], world axes.
        torque_limits: tau_max (n,) [N·m].
    """

    def __init__(self, reductions: Sequence[SupportReduction], n_interaction: int, *,
                 q_com: npt.ArrayLike, q_sup: npt.ArrayLike, q_int: npt.ArrayLike,
                 torque_limits: npt.ArrayLike) -> None:
        self.reductions = tuple(reductions)
        n_sup = len(self.reductions)
        sizes = [r.size for r in self.reductions] + [6] * n_interaction
        self.columns = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
        self.nx = int(self.columns[-1])
        psi = n_sup + n_interaction
        self.n_support = n_sup
        self.q_com = np.asarray(q_com, float).copy()
        self.weights = np.concatenate([np.asarray(q_sup, float), np.asarray(q_int, float)])
        if self.weights.shape != (6 * psi,) or self.q_com.shape != (6,):
            raise ValueError("q_com must have 6 entries, q_sup and q_int 6 per task")
        self.torque_limits = np.asarray(torque_limits, float).copy()
        n = self.torque_limits.shape[0]
        self.transform = np.zeros((6 * psi, self.nx))
        for k in range(n_interaction):
            c = self.columns[n_sup + k]
            self.transform[6 * (n_sup + k):6 * (n_sup + k) + 6, c:c + 6] = np.eye(6)
        self.offset = np.zeros(6 * psi)
        self._has_offset = any(np.any(r.offset != 0.0) for r in self.reductions)
        rows = sum(r.a.shape[0] for r in self.reductions)
        self.contact_a = np.zeros((rows, self.nx))
        self.contact_b = np.zeros(rows)
        start = 0
        for k, r in enumerate(self.reductions):
            stop = start + r.a.shape[0]
            self.contact_a[start:stop, self.columns[k]:self.columns[k + 1]] = r.a
            self.contact_b[start:stop] = r.b
            start = stop
        self.reference = np.zeros(6 * psi)
        # T^T Q T is constant when every support weight is isotropic within its force and its
        # torque block (R^T q I R = q I): then it is blkdiag(N_i^T Q_i N_i, Q_int)
        w = self.weights[:6 * n_sup].reshape(-1, 2, 3)
        self._gram = None
        if np.all(w == w[:, :, :1]):
            gram = np.zeros((self.nx, self.nx))
            for k in range(psi):
                cols = slice(self.columns[k], self.columns[k + 1])
                basis = self.reductions[k].basis if k < n_sup else np.eye(6)
                gram[cols, cols] = basis.T @ (self.weights[6 * k:6 * k + 6, None] * basis)
            self._gram = gram
        self.p = np.zeros((self.nx, self.nx))
        self.q = np.zeros(self.nx)
        self.torque_map = np.zeros((n, self.nx))
        self.torque_offset = np.zeros(n)

    def update(self, *, wrench_map: np.ndarray, joint_jacobian: np.ndarray,
               support_rotations: np.ndarray, com_wrench: np.ndarray,
               interaction_wrench: np.ndarray, support_default: np.ndarray | None = None
               ) -> None:
        """Refill P, q, B, c for one step.

        Args:
            wrench_map: G = Ad^T (6, 6 psi), world axes (3.21).
            joint_jacobian: J' (6 psi, n) (3.22).
            support_rotations: R_i (psi_sup, 3, 3), contact to world.
            com_wrench: w = m g0 + F_c^cpl (6,) [N, N·m] at the CoM, world axes.
            interaction_wrench: F_int^cpl (6 psi_int,).
            support_default: F_sup^def (6 psi_sup,), world axes (default 0).
        """
        t, f0 = self.transform, self.offset
        for k, r in enumerate(self.reductions):
            rot = support_rotations[k]
            rows, cols = 6 * k, slice(self.columns[k], self.columns[k + 1])
            t[rows:rows + 3, cols] = rot @ r.basis[:3]
            t[rows + 3:rows + 6, cols] = rot @ r.basis[3:]
            if self._has_offset:
                f0[rows:rows + 3] = rot @ r.offset[:3]
                f0[rows + 3:rows + 6] = rot @ r.offset[3:]
        n6 = 6 * self.n_support
        ref = self.reference
        if support_default is not None:
            ref[:n6] = support_default
        ref[n6:] = interaction_wrench
        ref[n6:] *= -1.0
        h = wrench_map @ t
        qh = self.q_com[:, None] * h
        np.matmul(h.T, qh, out=self.p)
        self.p += self._gram if self._gram is not None else t.T @ (self.weights[:, None] * t)
        if self._has_offset:
            np.matmul(qh.T, wrench_map @ f0 - com_wrench, out=self.q)
            self.q += t.T @ (self.weights * (f0 - ref))
            np.matmul(joint_jacobian.T, f0, out=self.torque_offset)
        else:
            np.matmul(qh.T, com_wrench, out=self.q)
            self.q += t.T @ (self.weights * ref)
            np.negative(self.q, out=self.q)
        np.matmul(joint_jacobian.T, t, out=self.torque_map)

    def wrenches(self, x: np.ndarray) -> np.ndarray:
        """Return F = T x + F0 (6 psi,) [N, N·m], world axes about each task frame."""
        return self.transform @ x + self.offset
