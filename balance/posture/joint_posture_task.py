"""Regularise the joints toward the standing posture (and the base toward upright)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from balance.dynamics.robot_model import RobotModel
from balance.posture.task import PostureTask

__all__ = ["JointPostureTask"]


class JointPostureTask(PostureTask):
    """e = (log(R_b R_b,d^T) * base_weight; q - q_d) (3 + n,) [rad]; low weight (a regulariser).

    Attributes:
        base_weight: relative weight of the base orientation rows (keeps the pelvis upright).
    """

    def __init__(self, joints: npt.ArrayLike, *, base_rotation: npt.ArrayLike | None = None,
                 weight: float = 1e-2, base_weight: float = 3.0) -> None:
        super().__init__("posture", weight=weight)
        self.joints = np.array(joints, dtype=float)
        self.base_rotation = np.eye(3) if base_rotation is None else np.array(base_rotation, float)
        self.base_weight = float(base_weight)

    def compute_error(self, robot: RobotModel) -> np.ndarray:
        """Return (base orientation error [rad]; joint error [rad]), shape (3 + n,)."""
        rot = pin.log3(robot.base_rotation() @ self.base_rotation.T)
        return np.concatenate([self.base_weight * rot, robot.q[7:] - self.joints])

    def compute_jacobian(self, robot: RobotModel) -> np.ndarray:
        """Return (3 + n, nv): base angular rows (world axes) and an identity on the joints."""
        jac = np.zeros((3 + robot.n_joints, robot.model.nv))
        jac[:3, 3:6] = self.base_weight * robot.base_rotation()
        jac[3:, 6:] = np.eye(robot.n_joints)
        return jac
