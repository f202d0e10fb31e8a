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

from balance.dynamics.robot_model import RobotModel

__all__ = ["TrackingFeedforward", "base_to_com_transform", "damped_pseudo_inverse",
           "task_space_feedforward", "task_space_transform"]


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


class TrackingFeedforward:
    """F_ff and tau_ff of one step by the shortcut (module docstring), from the robot's state.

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
        self._previous: tuple[np.ndarray, np.ndarray] | None = None
        self.t_bc = self.t_inv = np.zeros((0, 0))
        self.t_bc_dot = self.t_inv_dot = np.zeros((0, 0))

    def reset(self) -> None:
        """Forget the last step (the next one takes zero time derivatives)."""
        self._previous = None

    def compute(self, adjoint: np.ndarray, joint: np.ndarray, s: np.ndarray,
                s_dot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return (F_ff (6,) [N, N·m] at the CoM, world axes; tau_ff (n,) [N·m]).

        `adjoint` Ad (6 psi, 6), `joint` J' (6 psi, n) at this step; s = Omega xi_d and its
        derivative (6 + 6 psi,), world axes. Keeps T_bc, T_TS^-1 and their derivatives of this
        step as attributes.
        """
        robot = self.robot
        data = robot.data
        self.t_bc = base_to_com_transform(data.oMi[1].rotation,
                                          data.com[0] - data.oMi[1].translation,
                                          data.Jcom[:, 6:])
        _, self.t_inv = task_space_transform(adjoint, joint, self.rho)
        if self._previous is None:
            self.t_bc_dot = np.zeros_like(self.t_bc)
            self.t_inv_dot = np.zeros_like(self.t_inv)
        else:
            self.t_bc_dot = (self.t_bc - self._previous[0]) / self.timestep
            self.t_inv_dot = (self.t_inv - self._previous[1]) / self.timestep
        self._previous = (self.t_bc, self.t_inv)
        nu_d = self.t_inv @ s
        nu_d_dot = self.t_inv @ s_dot + self.t_inv_dot @ s
        mass = robot.mass_matrix_view()
        coriolis = pin.computeCoriolisMatrix(robot.model, data, robot.q, robot.v)
        base_nu_d = self.t_bc @ nu_d
        w = self.t_bc.T @ (mass @ (self.t_bc @ nu_d_dot + self.t_bc_dot @ nu_d)
                           + coriolis @ base_nu_d)
        pinv = self.t_inv[6:, 6:]
        tau_ff = joint.T @ (pinv.T @ w[6:])
        return w[:6].copy(), tau_ff
