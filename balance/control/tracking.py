"""MCB+'s feedforward (thesis 6.3): T_TS (6.34), its damped inverse (6.35), (6.52), F_ff, tau_ff.

With xi = T_TS nu, T_TS = [[I, 0], [Ad, J']] and T_TS^-1 = [[I, 0], [-(J')^+ Ad, (J')^+]],
(J')^+ = (J'^T J' + rho^2 I)^-1 J'^T (6.52) (J' is 6 psi x n, never square here), the left side
of (6.39) without gravity is T_TS^-T w with w = M nu_d_dot + C(q, nu) nu_d, nu_d = T_TS^-1 s,
s = Omega xi_d (the thesis notes' shortcut 1.4). Hence

    F_ff = w_c (6.43),   tau_ff = (J')^T ((J')^+)^T w_q = ((J')^+ J')^T w_q (6.51),

M, C in CoM coordinates nu = (x_c_dot; omega_b; q_dot) (3.20): M = T_bc^T M_b T_bc,
C nu_d = T_bc^T (C_b T_bc + M_b T_bc_dot) nu_d (3.19), with Pinocchio's base-coordinate M_b,
C_b. M, C, Ad, J' are taken at the actual state (PD+); C(q, nu) nu_d, not C(q, nu_d) nu_d.
The time derivatives of T_bc and T_TS^-1 along the actual motion are backward differences
over one control period (the thesis leaves how to form them open, AMB-4).
:func:`task_space_feedforward` is the explicit (6.43), (6.51) with Lambda and mu (6.36), which
the tests compare with the shortcut.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from scipy.linalg import lapack

from balance.dynamics.com_jacobian_workspace import ComJacobianWorkspace
from balance.dynamics.robot_model import RobotModel

__all__ = ["TrackingFeedforward", "base_to_com_transform", "damped_pseudo_inverse",
           "desired_task_velocities", "task_space_feedforward", "task_space_transform"]


def damped_pseudo_inverse(jacobian: np.ndarray, rho: float) -> np.ndarray:
    """Return (J^T J + rho^2 I)^-1 J^T (n, m) of J (m, n) (6.52), as J^T (J J^T + rho^2 I)^-1."""
    m = jacobian.shape[0]
    gram = jacobian @ jacobian.T
    gram[np.diag_indices(m)] += rho * rho
    return np.linalg.solve(gram, jacobian).T


def task_space_transform(adjoint: np.ndarray, joint: np.ndarray, rho: float
                         ) -> tuple[np.ndarray, np.ndarray]:
    """Return (T_TS (6 + 6 psi, 6 + n) (6.34), its damped inverse (6 + n, 6 + 6 psi) (6.35)).

    `adjoint`: Ad (6 psi, 6); `joint`: J' (6 psi, n); the inverse uses (J')^+_rho (6.52).
    """
    rows, n = joint.shape
    t = np.zeros((6 + rows, 6 + n))
    t[:6, :6] = np.eye(6)
    t[6:, :6] = adjoint
    t[6:, 6:] = joint
    pinv = damped_pseudo_inverse(joint, rho)
    t_inv = np.zeros((6 + n, 6 + rows))
    t_inv[:6, :6] = np.eye(6)
    t_inv[6:, :6] = -pinv @ adjoint
    t_inv[6:, 6:] = pinv
    return t, t_inv


def base_to_com_transform(base_rotation: np.ndarray, com_from_base: np.ndarray,
                          com_joint_jacobian: np.ndarray) -> np.ndarray:
    """Return T_bc (nv, nv) with nu_b = T_bc nu (3.19): Pinocchio's base velocity from CoM ones.

    nu_b = (R^T v_b; R^T omega; q_dot) (base axes), nu = (x_c_dot; omega; q_dot) (world);
    `com_from_base` = x_c - x_b [m], `com_joint_jacobian` = J_bc (3, n) (the CoM Jacobian's
    joint columns): v_b = x_c_dot + (x_c - x_b) x omega - J_bc q_dot.
    """
    n = com_joint_jacobian.shape[1]
    r_t = base_rotation.T
    p = com_from_base
    skew = np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])
    t = np.zeros((6 + n, 6 + n))
    t[:3, :3] = r_t
    t[:3, 3:6] = r_t @ skew
    t[:3, 6:] = -r_t @ com_joint_jacobian
    t[3:6, 3:6] = r_t
    t[6:, 6:] = np.eye(n)
    return t


def desired_task_velocities(rotations: np.ndarray, rotation_targets: np.ndarray,
                            twists: np.ndarray, twist_targets: np.ndarray,
                            accel_targets: np.ndarray, n_support: int, s: np.ndarray,
                            s_dot: np.ndarray) -> None:
    """Write s = Omega xi_d and s_dot = Omega xi_d_dot + Omega_dot xi_d (6 + 6 psi,), world.

    Inputs stacked over the compliance tasks (the CoM/base first, then the interactions):
    actual rotations R_A and twists (m, 3, 3), (m, 6), set-point rotations R_D, twists v_d and
    their derivatives. The supports' rows stay zero (v_sup,d = 0 on stationary ground, (6.38)).
    Omega = blkdiag(I, R_A R_D^T) (Table 4.4, parameters in W); Omega_dot acts on omega_d as
    omega_A x (R_A R_D^T omega_d) (the desired frame turning at omega_d itself).
    """
    s_rows, s_dot_rows = s.reshape(-1, 6), s_dot.reshape(-1, 6)
    for k in range(twists.shape[0]):  # the CoM/base (row 0), the interactions after the supports
        row = 0 if k == 0 else n_support + k
        relative = rotations[k] @ rotation_targets[k].T
        omega = relative @ twist_targets[k, 3:]
        s_rows[row, :3] = twist_targets[k, :3]
        s_rows[row, 3:] = omega
        s_dot_rows[row, :3] = accel_targets[k, :3]
        s_dot_rows[row, 3:] = relative @ accel_targets[k, 3:] + _cross(twists[k, 3:], omega)


def task_space_feedforward(m_bar: np.ndarray, c_bar: np.ndarray, t: np.ndarray,
                           t_inv: np.ndarray, t_inv_dot: np.ndarray, s: np.ndarray,
                           s_dot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return (F_ff (6,) (6.43), tau_ff (n,) (6.51)) from the task-space dynamics (6.36).

    Lambda = T^-T M T^-1, mu = T^-T C T^-1 + T^-T M d/dt(T^-1) (CoM coordinates, `m_bar`,
    `c_bar`); s = Omega xi_d, s_dot = d/dt(Omega xi_d) (6 + 6 psi,). F_ff = (Lambda_u +
    Ad^T Lambda_l) s_dot + (mu_u + Ad^T mu_l) s, tau_ff = J'^T (Lambda_l s_dot + mu_l s).
    Written out for the tests; the controller uses :class:`TrackingFeedforward`.
    """
    t_inv_t = t_inv.T
    lam = t_inv_t @ m_bar @ t_inv
    mu = t_inv_t @ c_bar @ t_inv + t_inv_t @ m_bar @ t_inv_dot
    adjoint, joint = t[6:, :6], t[6:, 6:]
    upper, lower = lam[:6] @ s_dot + mu[:6] @ s, lam[6:] @ s_dot + mu[6:] @ s
    return upper + adjoint.T @ lower, joint.T @ lower


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Return a x b of two 3-vectors (np.cross costs ~10 us a call)."""
    a0, a1, a2 = a.tolist()
    b0, b1, b2 = b.tolist()
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def _skew(p: np.ndarray) -> np.ndarray:
    """Return S(p) (3, 3) with S(p) x = p x x."""
    x, y, z = p.tolist()
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


class _Frame:
    """One step's T_bc and T_TS^-1 as factors, applied to vectors or (., k) stacks of them."""

    def __init__(self, data, base_rotation: np.ndarray, com: np.ndarray, adjoint: np.ndarray,
                 joint: np.ndarray, rho: float) -> None:
        self.rotation = base_rotation.copy()
        self.lever = _skew(com - data.oMi[1].translation)  # S(x_c - x_b)
        self.j_bc = data.Jcom[:, 6:].copy()
        self.adjoint = adjoint.copy()
        gram = joint @ joint.T
        gram.flat[::gram.shape[0] + 1] += rho * rho
        # (J')^+_rho = J'^T (J' J'^T + rho^2 I)^-1: one LAPACK Cholesky solve (numpy's inv
        # costs several times as much in call overhead at this size)
        _, solved, info = lapack.dposv(gram, joint, lower=1)
        if info != 0:
            raise np.linalg.LinAlgError(f"J' J'^T + rho^2 I is not positive definite ({info})")
        self.pinv = solved.T

    def t_inv(self, s: np.ndarray) -> np.ndarray:
        """T_TS^-1 s = (s_c; (J')^+ (s_t - Ad s_c)) (6 + n, ...)."""
        return np.concatenate([s[:6], self.pinv @ (s[6:] - self.adjoint @ s[:6])])

    def t_bc(self, nu: np.ndarray) -> np.ndarray:
        """T_bc nu = (R^T (v + (x_c - x_b) x omega - J_bc q_dot); R^T omega; q_dot) (nv, ...)."""
        r_t = self.rotation.T
        linear = nu[:3] + self.lever @ nu[3:6] - self.j_bc @ nu[6:]
        return np.concatenate([r_t @ linear, r_t @ nu[3:6], nu[6:]])

    def t_bc_transpose(self, y: np.ndarray) -> np.ndarray:
        """T_bc^T y (nv,): (R y_l; R y_w - (x_c - x_b) x R y_l; y_q - J_bc^T R y_l)."""
        force = self.rotation @ y[:3]
        return np.concatenate([force, self.rotation @ y[3:6] - self.lever @ force,
                               y[6:] - self.j_bc.T @ force])


class TrackingFeedforward:
    """F_ff and tau_ff of one step by the shortcut (module docstring), from the robot's state.

    T_bc and T_TS^-1 are applied as factors ((J')^+_rho formed once per step); the last step's
    are kept for the backward differences.

    Args:
        robot: the Pinocchio model (after :meth:`RobotModel.update_dynamics` at the step's
            state; its data is used for the Coriolis matrix).
        rho: the damping of (J')^+_rho (6.52).
        timestep: the control period [s] of the backward differences.
    """

    def __init__(self, robot: RobotModel, rho: float, timestep: float) -> None:
        self.robot = robot
        self.rho = float(rho)
        self.timestep = float(timestep)
        self._previous: _Frame | None = None

    def reset(self) -> None:
        """Forget the last step (the next one takes zero time derivatives)."""
        self._previous = None

    def compute(self, kinematics: ComJacobianWorkspace, s: np.ndarray, s_dot: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray]:
        """Return (F_ff (6,) [N, N·m] at the CoM, world axes; tau_ff (n,) [N·m]).

        `kinematics`: this step's workspace (Ad = its wrench map's transpose (6 psi, 6), J'
        (6 psi, n), R_b, x_c); s = Omega xi_d and its derivative (6 + 6 psi,), world axes.
        """
        robot, joint = self.robot, kinematics.joint
        now = _Frame(robot.data, kinematics.base_rotation, kinematics.com,
                     kinematics.wrench_map.T, joint, self.rho)
        before, self._previous = self._previous, now
        desired = now.t_inv(np.stack([s, s_dot], axis=1))  # (nu_d, T^-1 s_dot)
        nu_d = desired[:, 0]
        if before is not None:  # + d/dt(T^-1) s, a backward difference
            desired[:, 1] += (nu_d - before.t_inv(s)) / self.timestep
        base = now.t_bc(desired)  # (T_bc nu_d, T_bc nu_d_dot)
        base_nu_d, base_nu_d_dot = base[:, 0], base[:, 1]
        if before is not None:  # + d/dt(T_bc) nu_d
            base_nu_d_dot += (base_nu_d - before.t_bc(nu_d)) / self.timestep
        coriolis = pin.computeCoriolisMatrix(robot.model, robot.data, robot.q, robot.v)
        w = now.t_bc_transpose(robot.mass_matrix_view() @ base_nu_d_dot + coriolis @ base_nu_d)
        tau_ff = joint.T @ (now.pinv.T @ w[6:])  # ((J')^+ J')^T w_q
        return w[:6], tau_ff
