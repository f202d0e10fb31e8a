"""Reference CoM-based task Jacobians (3.21)-(3.23): v_i = Ad_i v_c + J'_i q_dot.

The straightforward formulas the tests hold the controller's ``ComJacobianWorkspace`` to
(v_c = (x_c_dot; omega_b)).

For frame i with world-aligned Jacobian J_i (joint part J_i^B), ``Ad_i = Ad(I, x_c - x_i)`` and
``J'_i = J_i^B - [J_bc; 0]`` where ``J_bc`` is the joint part of the CoM Jacobian (thesis-ch4-6a
section 0, derived from (3.18)). With these, tau = -J'^T F already contains gravity compensation.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from balance.dynamics.robot_model import RobotModel

__all__ = ["ComJacobians", "com_frame_jacobians", "com_coordinates_joint_inertia"]


@dataclass(frozen=True)
class ComJacobians:
    """Stacked CoM-coordinate Jacobians of psi frames.

    Attributes:
        adjoint: Ad = [Ad_1; ...; Ad_psi] (6 psi, 6), world axes, Ad_i = Ad(I, x_c - x_i) (3.21).
        joint: J' (6 psi, n) [m, 1], world axes (3.22).
        positions: frame origins x_i [m], world frame, shape (psi, 3).
        rotations: frame-to-world rotations, shape (psi, 3, 3).
    """

    adjoint: np.ndarray
    joint: np.ndarray
    positions: np.ndarray
    rotations: np.ndarray


def com_frame_jacobians(robot: RobotModel, frames: Sequence[str]) -> ComJacobians:
    """Return Ad and J' (3.21)-(3.23) for `frames` at the robot's last :meth:`RobotModel.update`."""
    com = robot.com()
    j_bc = robot.com_jacobian()[:, 6:]
    psi = len(frames)
    adjoint = np.zeros((6 * psi, 6))
    joint = np.zeros((6 * psi, robot.n_joints))
    positions = np.zeros((psi, 3))
    rotations = np.zeros((psi, 3, 3))
    for k, name in enumerate(frames):
        position = robot.frame_position(name)
        jac = robot.frame_jacobian(name)
        rows = slice(6 * k, 6 * k + 6)
        adjoint[rows] = np.eye(6)
        r = com - position
        adjoint[6 * k:6 * k + 3, 3:6] = ((0.0, -r[2], r[1]), (r[2], 0.0, -r[0]),
                                         (-r[1], r[0], 0.0))
        joint[rows] = jac[:, 6:]
        joint[6 * k:6 * k + 3] -= j_bc
        positions[k] = position
        rotations[k] = robot.frame_rotation(name)
    return ComJacobians(adjoint, joint, positions, rotations)


def com_coordinates_joint_inertia(robot: RobotModel, mass_matrix: np.ndarray) -> np.ndarray:
    """Return M_qq (n, n) of the CoM-coordinate inertia M_bar = T^T M T (3.20).

    T maps nu = (x_c_dot; omega_b; q_dot) to Pinocchio's v; its joint columns are
    (-R_b^T J_bc; 0; I), since x_b_dot = x_c_dot - omega_b x (x_c - x_b) - J_bc q_dot (3.19).
    """
    rotation = robot.base_rotation()
    t_q = np.zeros((robot.model.nv, robot.n_joints))
    t_q[:3] = -rotation.T @ robot.com_jacobian()[:, 6:]
    t_q[6:] = np.eye(robot.n_joints)
    return t_q.T @ mass_matrix @ t_q
