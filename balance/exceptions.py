"""Errors of the balance layer; each subclasses :class:`~feasibility.exceptions.StancelabError`."""

from __future__ import annotations

from collections.abc import Mapping

from feasibility.exceptions import StancelabError

__all__ = ["PostureUnreachable", "QpSolverError", "RobotModelError", "SimulationError"]


class RobotModelError(StancelabError):
    """A robot model or profile cannot be loaded or does not have a frame/joint it needs."""


class PostureUnreachable(StancelabError):
    """No joint configuration puts every contact frame on its pose with the CoM on target.

    Attributes:
        residuals: task name -> final residual norm ([m] for positions, [rad] for angles).
    """

    def __init__(self, message: str, residuals: Mapping[str, float]) -> None:
        super().__init__(message)
        self.residuals = dict(residuals)


class QpSolverError(StancelabError):
    """Clarabel failed on the wrench-distribution or posture QP.

    Attributes:
        status: the solver status as text (e.g. "PrimalInfeasible").
    """

    def __init__(self, message: str, status: str) -> None:
        super().__init__(message)
        self.status = status


class SimulationError(StancelabError):
    """The MuJoCo world cannot be built or the simulation became invalid (NaN state)."""
