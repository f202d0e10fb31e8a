"""Put the CoM on its target."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from balance.dynamics.robot_model import RobotModel
from balance.posture.task import PostureTask

__all__ = ["ComTask"]


class ComTask(PostureTask):
    """e = W (x_c - x_c,d) (3,) [m], world frame; J = W J_com (3, nv).

    W = diag(1, 1, height_weight): static balance depends on the horizontal CoM only (Sec. 3.6), so
    the height is a softer target (a straight-legged posture is singular for the controller).
    """

    def __init__(self, target: npt.ArrayLike, *, weight: float = 1e2,
                 height_weight: float = 0.1) -> None:
        super().__init__("com", weight=weight)
        self.target = np.array(target, dtype=float).reshape(3)
        self.scale = np.array([1.0, 1.0, height_weight])

    def compute_error(self, robot: RobotModel) -> np.ndarray:
        """Return W (x_c - x_c,d) [m], world frame, shape (3,)."""
        return self.scale * (robot.com() - self.target)

    def compute_jacobian(self, robot: RobotModel) -> np.ndarray:
        """Return W J_com (3, nv) [m]."""
        return self.scale[:, None] * robot.com_jacobian()

    def horizontal_error(self, robot: RobotModel) -> float:
        """Return the horizontal CoM error [m]."""
        return float(np.linalg.norm((robot.com() - self.target)[:2]))

    def height_error(self, robot: RobotModel) -> float:
        """Return the CoM height error [m] (signed, actual minus target)."""
        return float(robot.com()[2] - self.target[2])
