"""`McbController`: the basic multi-contact balancing controller (thesis 6.1) with (6.2).

One :meth:`McbController.step`:
1. kinematics at (q, v) (MuJoCo state converted in :mod:`balance.conventions`);
2. CoM/base compliance F_c^cpl (6.1) and interaction compliances F_int^cpl (6.3)-(6.5);
3. the cQP (6.9)-(6.14) on Clarabel, built once and updated;
4. tau = -J'^T F_opt (6.17) with the CoM-coordinate J' (3.22), which already compensates gravity;
5. tau' = tau + N_null tau_pose (6.31)-(6.33), clipped to the torque limits.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt

from balance.control.clarabel_solver import ClarabelWrenchSolver
from balance.control.compliance import cartesian_compliance
from balance.control.gains import McbGains
from balance.control.null_space import null_space_torque, posture_torque
from balance.control.wrench_qp import build_wrench_qp
from balance.conventions import mujoco_to_pinocchio_q, mujoco_to_pinocchio_v
from balance.dynamics.com_jacobians import com_coordinates_joint_inertia, com_frame_jacobians
from balance.dynamics.robot_model import RobotModel
from feasibility.contacts import Contact
from feasibility.spatial import Transform

__all__ = ["InteractionTask", "McbController", "McbStep", "SupportTask"]


@dataclass(frozen=True)
class SupportTask:
    """A support end-effector: a robot frame and its contact model.

    Attributes:
        name: the contact's name.
        frame: robot contact frame.
        a_local: rows (r, 6) on the local wrench (f; tau) about the frame origin, contact axes
            (the contact's face matrix, equalities as +- pairs).
        b: (r,) right-hand side [N, N·m].
    """

    name: str
    frame: str
    a_local: np.ndarray
    b: np.ndarray

    @classmethod
    def from_contact(cls, contact: Contact, frame: str) -> SupportTask:
        """Build from a feasibility contact (its face matrix, (3.42) / (3.44) / polygon)."""
        face = contact.face_matrix()
        a, b = [face.A], [face.b]
        if face.A_eq.shape[0]:
            a += [face.A_eq, -face.A_eq]
            b += [face.b_eq, -face.b_eq]
        return cls(contact.name, frame, np.vstack(a), np.concatenate(b))


@dataclass(frozen=True)
class InteractionTask:
    """An interaction end-effector held by a compliance (6.3) plus a feedforward wrench.

    Attributes:
        name: task name.
        frame: robot frame.
        transform_target_to_world: set point pose.
        feedforward: wrench (6,) [N, N·m] the robot exerts on the environment, world axes, about
            the frame (e.g. +z to hold a box, Exp. 2's 62 N).
    """

    name: str
    frame: str
    transform_target_to_world: Transform
    feedforward: np.ndarray = field(default_factory=lambda: np.zeros(6))


@dataclass(frozen=True)
class McbStep:
    """What one step commanded.

    Attributes:
        torques: tau' (n,) [N·m] sent to the motors.
        wrenches: F_opt (psi, 6) [N, N·m], world axes about each task frame (supports first).
        com_wrench: w = m g0 + F_c^cpl (6,) at the CoM, world axes.
        delta_c: Ad^T F - w (6,) (6.10).
        qp_status: Clarabel status; qp_solved: whether F_opt is this step's solution.
        energy: V_c^K + V_int^K [J] (6.23, potential part).
        time_dynamics: [s]; time_qp: [s]; time_total: [s].
    """

    torques: np.ndarray
    wrenches: np.ndarray
    com_wrench: np.ndarray
    delta_c: np.ndarray
    qp_status: str
    qp_solved: bool
    energy: float
    time_dynamics: float
    time_qp: float
    time_total: float


class McbController:
    """MCB for fixed supports and interaction tasks (regulation: v_d = 0).

    Args:
        robot: the Pinocchio model (its data is used as scratch space).
        supports: support tasks, psi_sup >= 1.
        interactions: interaction tasks.
        com_target: x_c,d [m], world frame.
        base_rotation_target: R_c,d = R_b,d (3, 3).
        joint_targets: q_d (n,) [rad] of the null-space posture controller.
        gains: every gain and weight.
        gravity: |g| [m/s^2].
        qp_solver: "clarabel" (default, interior point) or "osqp" (optional, warm-started ADMM).
    """

    def __init__(self, robot: RobotModel, *, supports: Sequence[SupportTask],
                 interactions: Sequence[InteractionTask] = (), com_target: npt.ArrayLike,
                 base_rotation_target: npt.ArrayLike, joint_targets: npt.ArrayLike,
                 gains: McbGains, gravity: float = 9.81,
                 qp_solver: Literal["clarabel", "osqp"] = "clarabel") -> None:
        self.robot = robot
        self.supports = tuple(supports)
        self.interactions = list(interactions)
        self.com_target = np.array(com_target, dtype=float)
        self.base_rotation_target = np.array(base_rotation_target, dtype=float)
        self.joint_targets = np.array(joint_targets, dtype=float)
        self.gains = gains
        self.gravity_wrench = np.array([0.0, 0.0, robot.mass * gravity, 0.0, 0.0, 0.0])
        self.frames = [s.frame for s in self.supports] + [t.frame for t in self.interactions]
        self._k_trans = np.diag(gains.com_stiffness)
        self._k_rot = np.diag(gains.base_rot_stiffness)
        self._d_com = np.diag(gains.com_damping + gains.base_rot_damping)
        self._k_int_t = np.diag(gains.int_stiffness[:3])
        self._k_int_r = np.diag(gains.int_stiffness[3:])
        self._d_int = np.diag(gains.int_damping)
        n_sup, n_int = len(self.supports), len(self.interactions)
        self._q_sup = np.tile(gains.q_sup, n_sup)
        self._q_int = np.tile(gains.q_int, n_int)
        self._tau_max = gains.torque_limit_fraction * robot.torque_limits
        self.qp_solver = qp_solver
        self._solver: ClarabelWrenchSolver | None = None
        self._last = np.zeros(6 * (n_sup + n_int))

    def set_com_target(self, com_target: npt.ArrayLike) -> None:
        """Move the CoM set point x_c,d [m], world frame."""
        self.com_target = np.array(com_target, dtype=float)

    def set_interaction_target(self, name: str, transform_target_to_world: Transform) -> None:
        """Move the set point of interaction task `name`."""
        for k, task in enumerate(self.interactions):
            if task.name == name:
                self.interactions[k] = InteractionTask(task.name, task.frame,
                                                       transform_target_to_world,
                                                       task.feedforward)
                return
        raise KeyError(f"no interaction task {name!r}")

    def step(self, qpos: npt.ArrayLike, qvel: npt.ArrayLike) -> McbStep:
        """Return the torques for MuJoCo state (qpos, qvel) (free joint first, see conventions)."""
        start = time.perf_counter()
        robot = self.robot
        q = mujoco_to_pinocchio_q(qpos)
        v = mujoco_to_pinocchio_v(qpos, qvel)
        robot.update(q, v)
        jac = com_frame_jacobians(robot, self.frames)
        rotation_b = robot.base_rotation()
        twist_c = np.concatenate([robot.com_velocity(), rotation_b @ v[3:6]])
        f_c, energy = cartesian_compliance(
            position=robot.com(), rotation=rotation_b, twist=twist_c,
            position_target=self.com_target, rotation_target=self.base_rotation_target,
            k_trans=self._k_trans, k_rot=self._k_rot, damping=self._d_com)
        n_sup = len(self.supports)
        f_int = []
        for k, task in enumerate(self.interactions):
            i = n_sup + k
            target = task.transform_target_to_world
            f_i, e_i = cartesian_compliance(
                position=jac.positions[i], rotation=jac.rotations[i],
                twist=robot.frame_twist(task.frame), position_target=target.translation,
                rotation_target=target.rotation, k_trans=self._k_int_t, k_rot=self._k_int_r,
                damping=self._d_int)
            f_int.append(f_i + task.feedforward)
            energy += e_i
        rows = []
        for k, support in enumerate(self.supports):
            r_t = jac.rotations[k].T
            a_world = np.hstack([support.a_local[:, :3] @ r_t, support.a_local[:, 3:] @ r_t])
            rows.append((support.name, a_world, support.b))
        w = self.gravity_wrench + f_c
        qp = build_wrench_qp(
            adjoint=jac.adjoint, joint_jacobian=jac.joint, contact_rows=rows, com_wrench=w,
            interaction_wrench=np.concatenate(f_int) if f_int else np.zeros(0),
            support_default=np.zeros(6 * n_sup), q_com=self.gains.q_com, q_sup=self._q_sup,
            q_int=self._q_int, torque_limits=self._tau_max)
        mass_matrix = robot.mass_matrix()
        m_qq = com_coordinates_joint_inertia(robot, mass_matrix)
        t_dyn = time.perf_counter() - start
        if self._solver is None:
            if self.qp_solver == "osqp":
                from balance.control.osqp_solver import OsqpWrenchSolver

                self._solver = OsqpWrenchSolver(qp)  # type: ignore[assignment]
            else:
                self._solver = ClarabelWrenchSolver(qp, tolerance=self.gains.qp_tolerance)
        solution = self._solver.solve(qp)
        if solution.solved:
            self._last = solution.x
        wrenches = self._last
        t_qp = solution.solve_time
        t1 = time.perf_counter()
        tau = -jac.joint.T @ wrenches
        tau_pose = posture_torque(q[7:], v[6:], self.joint_targets,
                                  stiffness=self.gains.posture_stiffness,
                                  damping=self.gains.posture_damping)
        tau += null_space_torque(jac.joint, m_qq, tau_pose)
        limits = robot.torque_limits
        tau = np.clip(tau, -limits, limits)
        t_dyn += time.perf_counter() - t1
        return McbStep(tau, wrenches.reshape(-1, 6).copy(), w,
                       jac.adjoint.T @ wrenches - w, solution.status, solution.solved,
                       energy, t_dyn, t_qp, time.perf_counter() - start)
