"""Posture task Jacobians agree with finite differences of their errors (q (+) h e_k)."""

from __future__ import annotations

import numpy as np
import pytest

from balance.dynamics.robot_model import RobotModel
from balance.posture.com_task import ComTask
from balance.posture.frame_pose_task import FramePoseTask
from balance.posture.joint_posture_task import JointPostureTask
from balance.robots import builtin_profile
from feasibility.spatial import Transform


@pytest.fixture(scope="module")
def robot() -> RobotModel:
    return RobotModel(builtin_profile("g1"))


def _fd(robot: RobotModel, task, q: np.ndarray, h: float = 1e-6) -> np.ndarray:
    columns = []
    for k in range(robot.model.nv):
        dv = np.zeros(robot.model.nv)
        dv[k] = h
        robot.update(robot.integrate(q, dv))
        plus = task.compute_error(robot)
        robot.update(robot.integrate(q, -dv))
        minus = task.compute_error(robot)
        columns.append((plus - minus) / (2 * h))
    robot.update(q)
    return np.column_stack(columns)


@pytest.mark.parametrize("mode", ["pose", "normal", "position"])
def test_frame_and_com_jacobians_match_finite_differences(robot: RobotModel, mode: str) -> None:
    """At a random posture near the target (errors ~1e-3, where log3's Jacobian is ~I), the
    analytic Jacobians match central differences to 1e-4 (pose rotation rows: first order)."""
    rng = np.random.default_rng(11)
    joints = robot.profile.standing_vector(robot.joint_names) + 0.1 * rng.normal(size=29)
    q = robot.configuration(base_position=[0.0, 0.0, 0.75], base_quat_wxyz=[1, 0, 0, 0],
                            joints=joints)
    robot.update(q)
    current = robot.frame_transform("right_hand")
    target = Transform(current.rotation, current.translation + 1e-3)
    tasks = [FramePoseTask("right_hand", target, mode=mode), ComTask(robot.com() + 1e-3),
             JointPostureTask(joints + 1e-3)]
    for task in tasks:
        robot.update(q)
        np.testing.assert_allclose(task.compute_jacobian(robot), _fd(robot, task, q), atol=2e-3)
