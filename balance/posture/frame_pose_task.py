"""Put a contact frame on its world pose (surfaces), or its position and normal (points)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from balance.dynamics.robot_model import RobotModel
from balance.posture.task import PostureTask
from feasibility.spatial import Transform, skew

__all__ = ["FramePoseTask"]


class FramePoseTask(PostureTask):
    """Frame `frame` onto `transform_target_to_world`.

    ``mode="pose"``: e = (x_i - x_d; log(R_i R_d^T)) (6,) [m, rad], world axes.
    ``mode="normal"``: e = (x_i - x_d; z_i - n_d) (6,), n_d the target z axis (point contacts keep
    a free rotation about their normal). Unlike z_i x n_d, z_i - n_d vanishes only when the normals
    agree, not when the frame is flipped (z_i = -n_d, a hand pressing with its other side).
    ``mode="position"``: e = x_i - x_d (3,) (hands holding a load).
    """

    def __init__(self, frame: str, transform_target_to_world: Transform, *, mode: str = "pose",
                 weight: float = 1e3) -> None:
        super().__init__(f"contact:{frame}", weight=weight)
        self.frame = frame
        self.target = transform_target_to_world
        self.mode = mode

    def compute_error(self, robot: RobotModel) -> np.ndarray:
        """Return (position error [m]; orientation error [rad]) in world axes, shape (6,)."""
        current = robot.frame_transform(self.frame)
        position = current.translation - self.target.translation
        if self.mode == "position":
            return position
        if self.mode == "normal":
            rot = current.rotation[:, 2] - self.target.rotation[:, 2]
        else:
            rot = pin.log3(current.rotation @ self.target.rotation.T)
        return np.concatenate([position, rot])

    def compute_jacobian(self, robot: RobotModel) -> np.ndarray:
        """Return (6, nv): world-aligned frame Jacobian (rotation rows adapted to the error)."""
        jac = robot.frame_jacobian(self.frame).copy()
        if self.mode == "position":
            return jac[:3]
        if self.mode == "normal":
            z = robot.frame_transform(self.frame).rotation[:, 2]
            # d/dt (z - n_d) = omega x z = -S(z) omega
            jac[3:] = -skew(z) @ jac[3:]
        return jac
