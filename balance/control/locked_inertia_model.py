"""The locked-inertia model of thesis 8.2: (8.20) discretised (8.21) and predicted (8.22).

With the joints locked the robot is one rigid body at the CoM frame C (x_c, R_b):

    M_cc v_c_dot = m g_down + Ad_sup^T F_sup                                   (8.20)

M_cc = blkdiag(m I, I_c) in world axes (I_c the composite inertia about the CoM) and g_down the
gravity wrench pointing DOWN (the thesis prints +m g0, the Ch. 6 wrench that compensates gravity:
docs/conventions.md). The model depends on the support wrenches only through their resultant at
the CoM, W = Ad_sup^T F_sup = G F (6,), so the discrete matrices here act on W; the full cQP-MPC
multiplies by G, the reduced one keeps W as its variable.

State zeta = (x_c, phi, x_c_dot, omega) (12,), omega the locked body's angular velocity
I_c^-1 L_c (:func:`average_angular_velocity`; the pelvis rate omega_b also holds the internal
motion the model drops: fed back, the G1 pitched at 8 rad/s 10 ms after a set-point step and fell);
phi = log(R_b R_ref^T) (3,) is the rotation vector
of the base relative to a reference orientation (world axes), phi_dot = J_l(phi)^-1 omega
(Phi' of (8.21)); singular only at a 180 deg error, not at pitch +-90 deg as the thesis's RPY
angles are. Euler step (8.21) with period T:

    zeta[l+1] = [[I, T Phi], [0, I]] zeta[l] + [0; T M_cc^-1] W[l] + c,   c = (0; T (0, 0, -|g|); 0)

(the thesis's c_hat = (0; T M_cc^-1 g0) misses the mass and has the Ch. 6 sign).

Phi, M_cc and G are frozen over the horizon (8.22).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

__all__ = ["LockedInertiaModel", "Prediction", "average_angular_velocity", "composite_inertia",
           "cross", "left_jacobian_inverse", "locked_inertia_state", "rotation_log", "skew3"]


def skew3(v: np.ndarray) -> np.ndarray:
    """Return S(v) (3, 3), S(v) b = v x b (no input checks: the controller's hot path)."""
    x, y, z = float(v[0]), float(v[1]), float(v[2])
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Return a x b over the last axis of (..., 3) arrays (np.cross without its axis handling)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return np.stack([a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
                     a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
                     a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]], axis=-1)


def rotation_log(rotation: npt.ArrayLike) -> np.ndarray:
    """Return the rotation vector phi (3,) [rad] with exp(S(phi)) = R, |phi| <= pi."""
    r = np.asarray(rotation, float)
    cos = min(1.0, max(-1.0, 0.5 * (np.trace(r) - 1.0)))
    angle = float(np.arccos(cos))
    vee = 0.5 * np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    if angle < 1e-7:
        return vee
    if np.pi - angle < 1e-6:  # near pi: axis from the symmetric part
        axis = np.sqrt(np.maximum(0.0, (np.diag(r) + 1.0) / 2.0))
        axis *= np.where(vee >= 0.0, 1.0, -1.0)
        return angle * axis / np.linalg.norm(axis)
    return angle / np.sin(angle) * vee


def left_jacobian_inverse(phi: npt.ArrayLike) -> np.ndarray:
    """Return J_l(phi)^-1 (3, 3): phi_dot = J_l^-1 omega for R = exp(S(phi)) R_ref, omega in W."""
    phi = np.asarray(phi, float)
    angle = float(np.linalg.norm(phi))
    s = skew3(phi)
    if angle < 1e-6:
        return np.eye(3) - 0.5 * s + s @ s / 12.0
    coef = (1.0 - 0.5 * angle * np.sin(angle) / (1.0 - np.cos(angle))) / angle**2
    return np.eye(3) - 0.5 * s + coef * s @ s


def composite_inertia(mass_matrix: np.ndarray, mass: float, com: np.ndarray,
                      base_position: np.ndarray, base_rotation: np.ndarray) -> np.ndarray:
    """Return M_cc = blkdiag(m I, I_c) (6, 6) [kg, kg m^2], world axes, about the CoM.

    From Pinocchio's M (free-flyer velocity in base axes): its angular base block is the locked
    robot's rotational inertia about the base origin in base axes; the parallel-axis theorem
    moves it to the CoM, R_b rotates it to world axes.
    """
    c = base_rotation.T @ (com - base_position)
    s = skew3(c)
    i_c = mass_matrix[3:6, 3:6] + mass * s @ s  # I_O = I_c - m S(c)^2
    m_cc = np.zeros((6, 6))
    m_cc[:3, :3] = mass * np.eye(3)
    m_cc[3:, 3:] = base_rotation @ i_c @ base_rotation.T
    return m_cc


def average_angular_velocity(mass_matrix: np.ndarray, v: np.ndarray, mass: float,
                             com: np.ndarray, base_position: np.ndarray,
                             base_rotation: np.ndarray, inertia: np.ndarray) -> np.ndarray:
    """Return omega_c = I_c^-1 L_c (3,) [rad/s], world axes: the locked body's angular velocity.

    L_c is the whole robot's angular momentum about the CoM (Pinocchio's free-flyer rows of
    M v are the spatial momentum in base axes about the base origin). It is what (8.20)
    predicts exactly (L_c_dot = the resultant torque at the CoM); the pelvis rate omega_b
    also carries the internal motion M_cq q_dot that the locked model drops.
    """
    momentum = mass_matrix[:6] @ v
    c = base_rotation.T @ (com - base_position)
    l_c = momentum[3:] - cross(c, momentum[:3])
    return np.linalg.solve(inertia[3:, 3:], base_rotation @ l_c)


def locked_inertia_state(com: np.ndarray, base_rotation: np.ndarray, com_velocity: np.ndarray,
                         base_angular_velocity: np.ndarray, reference_rotation: np.ndarray
                         ) -> np.ndarray:
    """Return zeta = (x_c, log(R_b R_ref^T), x_c_dot, omega) (12,) [m, rad, m/s, rad/s], W axes.

    `base_angular_velocity` is the angular part of v_c: omega_b, or (the controller's choice)
    the locked body's :func:`average_angular_velocity`.
    """
    return np.concatenate([com, rotation_log(base_rotation @ reference_rotation.T),
                           com_velocity, base_angular_velocity])


@dataclass(frozen=True)
class Prediction:
    """zeta_s = A_s zeta[l] + B_s W_s + c_s over N steps (8.22), W_s = (W[l], ..., W[l+N-1]).

    Attributes:
        a_s: (12 N, 12); b_s: (12 N, 6 N), block lower triangular; c_s: (12 N,).
    """

    a_s: np.ndarray
    b_s: np.ndarray
    c_s: np.ndarray

    @property
    def horizon(self) -> int:
        """N, the number of predicted steps."""
        return self.a_s.shape[0] // 12


@dataclass(frozen=True)
class LockedInertiaModel:
    """(8.20)-(8.21) at one state, frozen: M_cc, Phi and the period.

    Attributes:
        inertia: M_cc (6, 6), world axes about the CoM.
        phi_map: Phi' = J_l(phi)^-1 (3, 3).
        period: T [s].
        gravity: |g| [m/s^2] (acceleration -|g| e_z).
    """

    inertia: np.ndarray
    phi_map: np.ndarray
    period: float
    gravity: float = 9.81

    def discrete(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Return (A (12, 12), B_w (12, 6), c (12,)) of (8.21), B_w acting on the resultant W."""
        t = self.period
        a = np.eye(12)
        a[:3, 6:9] = t * np.eye(3)
        a[3:6, 9:12] = t * self.phi_map
        b = np.zeros((12, 6))
        b[6:] = t * np.linalg.inv(self.inertia)
        c = np.zeros(12)
        c[8] = -t * self.gravity  # T M^-1 m g_down: the corrected sign (8.20)
        return a, b, c

    def predict(self, horizon: int) -> Prediction:
        """Return the N-step prediction (8.22) with the matrices frozen.

        A = I + E with E^2 = 0 (E: the T Phi blocks), so A^k = I + k E and
        zeta[i] = (I + i E) zeta[0] + sum_j (B + (i - 1 - j) E B) W[j] + (i c + i (i - 1)/2 E c).
        """
        a, b, c = self.discrete()
        n = horizon
        e = a - np.eye(12)
        steps = np.arange(1, n + 1, dtype=float)
        a_s = (np.eye(12)[None] + steps[:, None, None] * e[None]).reshape(12 * n, 12)
        lag = np.subtract.outer(np.arange(n), np.arange(n)).astype(float)
        lower = (lag >= 0.0).astype(float)
        # kron(lower, B) + kron(lower * lag, E B), written as one broadcast
        b_s = (lower[:, None, :, None] * b[None, :, None, :]
               + (lower * lag)[:, None, :, None] * (e @ b)[None, :, None, :]
               ).reshape(12 * n, 6 * n)
        c_s = (steps[:, None] * c + (steps * (steps - 1) / 2)[:, None] * (e @ c)).reshape(-1)
        return Prediction(a_s, b_s, c_s)
