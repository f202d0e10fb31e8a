"""Posture generation: joints that put every contact frame on its pose with the CoM on target.

Gauss-Newton on the weighted tasks: each iteration solves the QP built by :func:`build_posture_qp`
(min sum_k w_k ||J_k dv + e_k||^2 + lambda ||dv||^2, joint limits as bounds) with Clarabel, then
q <- q (+) dv. The result reports every task's residual; :func:`solve_posture` raises
:class:`PostureUnreachable` when a contact or the CoM stays off target.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

import clarabel
import numpy as np
import numpy.typing as npt
from scipy import sparse

from balance.conventions import pinocchio_to_mujoco_qpos
from balance.dynamics.robot_model import RobotModel
from balance.exceptions import PostureUnreachable, QpSolverError
from balance.posture.com_task import ComTask
from balance.posture.frame_pose_task import FramePoseTask
from balance.posture.joint_posture_task import JointPostureTask
from balance.posture.task import PostureTask

__all__ = ["PostureQp", "PostureResult", "build_posture_qp", "solve_posture"]


@dataclass(frozen=True)
class PostureQp:
    """min 1/2 dv^T P dv + q^T dv  s.t.  A dv <= b (joint limits, step bound).

    Attributes:
        p: Hessian (nv, nv).
        q: gradient (nv,).
        a: inequality matrix (m, nv).
        b: bounds (m,) [rad for joints, m/rad for the base step].
    """

    p: np.ndarray
    q: np.ndarray
    a: np.ndarray
    b: np.ndarray


@dataclass(frozen=True)
class PostureResult:
    """A solved posture.

    Attributes:
        q: configuration (nq,), Pinocchio order (base quaternion x, y, z, w).
        residuals: task name -> ||e|| ([m] positions and CoM, combined [m]/[rad] for poses).
        iterations: Gauss-Newton iterations used.
        converged: True when every contact and the CoM are within tolerance.
    """

    q: np.ndarray
    residuals: Mapping[str, float]
    iterations: int
    converged: bool

    @property
    def qpos(self) -> np.ndarray:
        """The configuration as MuJoCo qpos (nq,): base quaternion (w, x, y, z)."""
        return pinocchio_to_mujoco_qpos(self.q)


def build_posture_qp(robot: RobotModel, tasks: Sequence[PostureTask], *, damping: float = 1e-4,
                     max_step: float = 0.2) -> PostureQp:
    """Return the QP of one Gauss-Newton step at the robot's last update."""
    nv = robot.model.nv
    p = damping * np.eye(nv)
    q = np.zeros(nv)
    for task in tasks:
        jac = task.compute_jacobian(robot)
        err = task.compute_error(robot)
        p += task.weight * jac.T @ jac
        q += task.weight * jac.T @ err
    upper = np.minimum(robot.q_upper - robot.q[7:], max_step)
    lower = np.maximum(robot.q_lower - robot.q[7:], -max_step)
    a = np.zeros((2 * nv, nv))
    a[:nv] = np.eye(nv)
    a[nv:] = -np.eye(nv)
    b = np.concatenate([np.full(6, max_step), np.maximum(upper, 0.0),
                        np.full(6, max_step), np.maximum(-lower, 0.0)])
    return PostureQp(p, q, a, b)


def _solve_qp(qp: PostureQp) -> np.ndarray:
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    solver = clarabel.DefaultSolver(sparse.csc_matrix(np.triu(qp.p)), qp.q,
                                    sparse.csc_matrix(qp.a), qp.b,
                                    [clarabel.NonnegativeConeT(qp.a.shape[0])], settings)
    solution = solver.solve()
    status = str(solution.status)
    if "Solved" not in status:
        raise QpSolverError(f"posture QP failed: {status}", status)
    return np.array(solution.x)


def solve_posture(
    robot: RobotModel,
    *,
    contacts: Sequence[FramePoseTask],
    com_target: npt.ArrayLike,
    extra: Sequence[FramePoseTask] = (),
    q_initial: npt.ArrayLike,
    joints_reference: npt.ArrayLike,
    max_iterations: int = 300,
    position_tolerance: float = 1e-3,
    angle_tolerance: float = 1e-2,
    com_tolerance: float = 3e-3,
    height_tolerance: float = 0.1,
) -> PostureResult:
    """Find q with every contact frame on its target and the CoM at `com_target` [m], world.

    The horizontal CoM must be within `com_tolerance` [m]; its height within `height_tolerance`
    [m] (a soft target, see :class:`ComTask`).

    Returns:
        The :class:`PostureResult` (joint limits hold by construction).

    Raises:
        PostureUnreachable: a contact or the CoM is off by more than the tolerances after
            `max_iterations`; the message names the worst task and its residual.
    """
    com_task = ComTask(com_target)
    contacts = [*contacts, *extra]
    tasks: list[PostureTask] = [*contacts, com_task, JointPostureTask(joints_reference)]
    q = np.array(q_initial, dtype=float)
    iterations = 0

    offsets: dict[str, str] = {}

    def off_target() -> dict[str, float]:
        bad = {}
        for task in contacts:
            err = task.compute_error(robot)
            position, angle = float(np.linalg.norm(err[:3])), float(np.linalg.norm(err[3:]))
            if position > position_tolerance or angle > angle_tolerance:
                bad[task.name] = float(np.linalg.norm(err))
                offsets[task.name] = (f"{position * 100:.1f} cm" if err.size == 3 else
                                      f"{position * 100:.1f} cm and {np.degrees(angle):.1f} deg")
        if com_task.horizontal_error(robot) > com_tolerance:
            bad["com"] = com_task.horizontal_error(robot)
        if abs(com_task.height_error(robot)) > height_tolerance:
            bad["com_height"] = abs(com_task.height_error(robot))
        return bad

    for iterations in range(1, max_iterations + 1):  # noqa: B007 - reported after the loop
        robot.update(q)
        qp = build_posture_qp(robot, tasks)
        dv = _solve_qp(qp)
        q = robot.integrate(q, dv)
        if np.linalg.norm(dv) < 1e-7:
            break
    robot.update(q)
    residuals_all = {task.name: task.residual(robot) for task in tasks}
    residuals_all["com"] = com_task.horizontal_error(robot)
    residuals_all["com_height"] = com_task.height_error(robot)
    residuals = MappingProxyType(residuals_all)
    bad = off_target()
    if bad:
        contacts_off = [name for name in bad if name in offsets]
        worst = max(contacts_off or bad, key=bad.__getitem__)  # a missed contact is the cause
        what = (f"{worst.removeprefix('contact:')} stays {offsets[worst]} off its pose"
                if worst in offsets else f"the CoM ({worst}) stays {bad[worst] * 100:.1f} cm off")
        raise PostureUnreachable(
            f"posture unreachable: {what} after {iterations} iterations (off target: "
            f"{', '.join(sorted(bad))})", residuals)
    return PostureResult(q, residuals, iterations, converged=True)
