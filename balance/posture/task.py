"""`PostureTask`: a residual e(q) and its Jacobian de/dv, weighted in the posture QP."""

from __future__ import annotations

import abc

import numpy as np

from balance.dynamics.robot_model import RobotModel

__all__ = ["PostureTask"]


class PostureTask(abc.ABC):
    """One least-squares term ``weight * ||J dv + e||^2`` of the posture QP.

    Attributes:
        name: the task's name in residual reports.
        weight: its weight [1/unit^2]; contact and CoM tasks dominate the posture regulariser.
    """

    def __init__(self, name: str, *, weight: float) -> None:
        self.name = name
        self.weight = float(weight)

    @abc.abstractmethod
    def compute_error(self, robot: RobotModel) -> np.ndarray:
        """Return e(q) (k,) at the robot's last update (units per task: [m], [rad])."""

    @abc.abstractmethod
    def compute_jacobian(self, robot: RobotModel) -> np.ndarray:
        """Return de/dv (k, nv), with v Pinocchio's generalised velocity."""

    def residual(self, robot: RobotModel) -> float:
        """Return ||e(q)|| (the value reported by :class:`PostureResult`)."""
        return float(np.linalg.norm(self.compute_error(robot)))
