"""Cartesian compliances of chapter 4, parameters in world axes (ref = W), as the MCB uses them.

Translational stiffness (4.15): F_A = (-K_trans x_DA; 0) with x_DA = x_A - x_D.
Rotational stiffness (4.22, 4.28): co-stiffness K~ = tr(K_rot)/2 I - K_rot,
S(tau_A) = K~ R_D R_A^T - R_A R_D^T K~; small errors give tau_A ~= -K_rot theta.
Damping (4.32): F_A = -D (v_A - Omega_AD v_D), Omega_AD = blkdiag(I, R_A R_D^T) (Table 4.4).
All wrenches are (f [N]; tau [N·m]) acting on frame A, world axes, about A's origin.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

__all__ = [
    "CartesianCompliance",
    "StackedCompliances",
    "cartesian_compliance",
    "co_stiffness",
    "damping_wrench",
    "rotational_potential_quaternion",
    "rotational_potential_trace",
    "rotational_torque",
    "translational_wrench",
]


def co_stiffness(k_rot: npt.ArrayLike) -> np.ndarray:
    """Return K~ = tr(K)/2 I - K (3, 3) [N·m/rad] (4.22)."""
    k = np.asarray(k_rot, dtype=float)
    return 0.5 * np.trace(k) * np.eye(3) - k


def translational_wrench(x_a: npt.ArrayLike, x_d: npt.ArrayLike,
                         k_trans: npt.ArrayLike) -> np.ndarray:
    """Return F_A = (-K x_DA; 0) (6,) [N, N·m], world axes (4.15)."""
    f = -np.asarray(k_trans, float) @ (np.asarray(x_a, float) - np.asarray(x_d, float))
    return np.concatenate([f, np.zeros(3)])


def rotational_torque(rotation_a: npt.ArrayLike, rotation_d: npt.ArrayLike,
                      k_rot: npt.ArrayLike) -> np.ndarray:
    """Return tau_A (3,) [N·m], world axes: vee(K~ R_D R_A^T - R_A R_D^T K~) (4.28)."""
    r_a = np.asarray(rotation_a, float)
    r_d = np.asarray(rotation_d, float)
    k_tilde = co_stiffness(k_rot)
    s = k_tilde @ r_d @ r_a.T - r_a @ r_d.T @ k_tilde
    return np.array([s[2, 1], s[0, 2], s[1, 0]])


def rotational_potential_trace(rotation_a: npt.ArrayLike, rotation_d: npt.ArrayLike,
                               k_rot: npt.ArrayLike) -> float:
    """Return V = -tr(R_A^T K~ R_D) + tr(K~) [J] (4.22), ref W."""
    k_tilde = co_stiffness(k_rot)
    return float(-np.trace(np.asarray(rotation_a, float).T @ k_tilde
                           @ np.asarray(rotation_d, float)) + np.trace(k_tilde))


def rotational_potential_quaternion(rotation_a: npt.ArrayLike, rotation_d: npt.ArrayLike,
                                    k_rot: npt.ArrayLike) -> float:
    """Return V = 2 eps^T R_D^T K R_D eps [J] (4.18), eps the vector part of quat(R_D^T R_A)."""
    from feasibility.spatial import matrix_to_quat_wxyz

    r_d = np.asarray(rotation_d, float)
    eps = matrix_to_quat_wxyz(r_d.T @ np.asarray(rotation_a, float))[1:]
    return float(2.0 * eps @ r_d.T @ np.asarray(k_rot, float) @ r_d @ eps)


def damping_wrench(twist_a: npt.ArrayLike, twist_d: npt.ArrayLike, damping: npt.ArrayLike,
                   *, rotation_a: npt.ArrayLike, rotation_d: npt.ArrayLike) -> np.ndarray:
    """Return F_A = -D (v_A - Omega_AD v_D) (6,), Omega_AD = blkdiag(I, R_A R_D^T) (4.32)."""
    v_d = np.array(twist_d, dtype=float)
    v_d[3:] = np.asarray(rotation_a, float) @ np.asarray(rotation_d, float).T @ v_d[3:]
    return -np.asarray(damping, float) @ (np.asarray(twist_a, float) - v_d)


class CartesianCompliance:
    """(4.10) with v_D = 0: the gains of one task, co-stiffness precomputed.

    The controller evaluates all its tasks together with :class:`StackedCompliances`.

    Args:
        k_trans: K_trans (3, 3) [N/m], world axes.
        k_rot: K_rot (3, 3) [N·m/rad], symmetric.
        damping: D (6, 6) [N·s/m, N·m·s/rad].
    """

    def __init__(self, k_trans: npt.ArrayLike, k_rot: npt.ArrayLike,
                 damping: npt.ArrayLike) -> None:
        self.k_trans = np.array(k_trans, dtype=float)
        self.k_rot = np.array(k_rot, dtype=float)
        self.k_tilde = co_stiffness(self.k_rot)
        self.damping = np.array(damping, dtype=float)
        self._trace = float(np.trace(self.k_tilde))
        self._symmetric = bool(np.array_equal(self.k_tilde, self.k_tilde.T))

    def evaluate(self, position: np.ndarray, rotation: np.ndarray, twist: np.ndarray,
                 position_target: np.ndarray, rotation_target: np.ndarray
                 ) -> tuple[np.ndarray, float]:
        """Return (F_A (6,) [N, N·m] on frame A, world axes; V^K [J]).

        One task of :class:`StackedCompliances` (the controller's form, all tasks at once).
        """
        wrenches, energy = StackedCompliances([self]).evaluate(
            position[None], rotation[None], twist[None], position_target[None],
            rotation_target[None])
        return wrenches[0].copy(), energy


class StackedCompliances:
    """Several :class:`CartesianCompliance` evaluated in one pass: (4.10) on stacked arrays.

    The controller's CoM/base compliance and its interaction compliances, one set of numpy
    calls for all of them.

    Args:
        compliances: m compliances (each with its own gains).
    """

    #: flat indices of S[2, 1], S[0, 2], S[1, 0] and of their transposes in a row-major 3x3
    _VEE = np.array([[7, 2, 3], [5, 6, 1]])

    def __init__(self, compliances: Sequence[CartesianCompliance]) -> None:
        m = len(compliances)
        self.k_trans = np.stack([c.k_trans for c in compliances])
        self.k_tilde = np.stack([c.k_tilde for c in compliances])
        self.damping = np.stack([c.damping for c in compliances])
        self._trace = float(sum(c._trace for c in compliances))  # noqa: SLF001 - same family
        self._symmetric = all(c._symmetric for c in compliances)  # noqa: SLF001
        # diagonal gains (the controller's) act elementwise
        k_diag, d_diag = self._diagonal(self.k_trans), self._diagonal(self.damping)
        self._neg_k_diag = None if k_diag is None else -k_diag
        self._d_diag = d_diag
        # vee(S) and vee(S^T) of the stacked (m, 3, 3) S, as flat indices
        self._vee = (9 * np.arange(m)[:, None] + self._VEE[:, None, :]).reshape(2, m, 3)
        self.wrenches = np.zeros((m, 6))

    @staticmethod
    def _diagonal(gains: np.ndarray) -> np.ndarray | None:
        diag = np.diagonal(gains, axis1=1, axis2=2).copy()
        full = np.zeros_like(gains)
        np.einsum("kii->ki", full)[:] = diag
        return diag if np.array_equal(full, gains) else None

    def evaluate(self, positions: np.ndarray, rotations: np.ndarray, twists: np.ndarray,
                 position_targets: np.ndarray, rotation_targets: np.ndarray
                 ) -> tuple[np.ndarray, float]:
        """Return (F_A (m, 6) [N, N·m], world axes, each on its frame A; sum of V^K [J]).

        Inputs stacked: positions (m, 3), rotations (m, 3, 3), twists (m, 6), targets (m, 3)
        and (m, 3, 3). The returned array is reused by the next call.
        """
        wrench = self.wrenches
        force, torque = wrench[:, :3], wrench[:, 3:]
        dx = positions - position_targets
        if self._neg_k_diag is not None:
            np.multiply(self._neg_k_diag, dx, out=force)
        else:
            np.matmul(self.k_trans, dx[:, :, None], out=force[:, :, None])
            np.negative(force, out=force)
        energy = -0.5 * float(np.vdot(dx, force))  # 1/2 dx^T K dx
        k_rd = self.k_tilde @ rotation_targets
        s = k_rd @ rotations.transpose(0, 2, 1)  # K~ R_D R_A^T
        if self._symmetric:  # R_A R_D^T K~ = (K~ R_D R_A^T)^T: vee(S - S^T)
            np.subtract(s.take(self._vee[0]), s.take(self._vee[1]), out=torque)
        else:
            s -= rotations @ (rotation_targets.transpose(0, 2, 1) @ self.k_tilde)
            torque[:] = s.take(self._vee[0])
        if self._d_diag is not None:
            wrench -= self._d_diag * twists
        else:
            wrench -= (self.damping @ twists[:, :, None])[:, :, 0]
        energy += self._trace - float(np.vdot(rotations, k_rd))
        return wrench, energy


def cartesian_compliance(
    *,
    position: npt.ArrayLike,
    rotation: npt.ArrayLike,
    twist: npt.ArrayLike,
    position_target: npt.ArrayLike,
    rotation_target: npt.ArrayLike,
    k_trans: npt.ArrayLike,
    k_rot: npt.ArrayLike,
    damping: npt.ArrayLike,
) -> tuple[np.ndarray, float]:
    """Return (F_A (6,) [N, N·m] on frame A, world axes; stored energy V^K [J]) (4.10), v_D = 0.

    Used for the CoM/base compliance (6.1) (A = frame C: x_c and R_b) and the interaction
    compliances (6.3). The sum of :func:`translational_wrench`, :func:`rotational_torque` and
    :func:`damping_wrench` with :func:`rotational_potential_trace`, written out once
    (:class:`StackedCompliances`, which the controller evaluates for all its tasks at once).
    """
    return CartesianCompliance(k_trans, k_rot, damping).evaluate(
        np.asarray(position, float), np.asarray(rotation, float), np.asarray(twist, float),
        np.asarray(position_target, float), np.asarray(rotation_target, float))
