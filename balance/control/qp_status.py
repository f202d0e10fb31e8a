"""The status of a controller step's cQP: an enum with a message table (no bare strings).

Clarabel's and OSQP's status names map onto the same members, so a trajectory reads the same
whichever solver ran it.
"""

from __future__ import annotations

import enum

__all__ = ["QpStatus"]


class QpStatus(enum.Enum):
    """How the cQP of one step ended."""

    SOLVED = "solved"
    ALMOST_SOLVED = "almost_solved"
    PRIMAL_INFEASIBLE = "primal_infeasible"
    DUAL_INFEASIBLE = "dual_infeasible"
    MAX_ITERATIONS = "max_iterations"
    MAX_TIME = "max_time"
    NUMERICAL_ERROR = "numerical_error"
    UNSOLVED = "unsolved"

    @property
    def solved(self) -> bool:
        """Whether the step's wrenches are this QP's solution (SOLVED or ALMOST_SOLVED)."""
        return self in (QpStatus.SOLVED, QpStatus.ALMOST_SOLVED)

    @property
    def message(self) -> str:
        """One-line human explanation of the status."""
        return _MESSAGES[self]

    @classmethod
    def from_solver(cls, name: str) -> QpStatus:
        """The member of a Clarabel or OSQP status name (``"AlmostSolved"``, ``"solved"``...).

        A name neither solver documents is NUMERICAL_ERROR (the step did not solve).
        """
        return _SOLVER_NAMES.get(name, QpStatus.NUMERICAL_ERROR)


_MESSAGES = {
    QpStatus.SOLVED: "solved",
    QpStatus.ALMOST_SOLVED: "solved to a reduced accuracy",
    QpStatus.PRIMAL_INFEASIBLE: "infeasible: no contact wrenches satisfy the constraints",
    QpStatus.DUAL_INFEASIBLE: "unbounded: the cost has no minimum (a modelling error)",
    QpStatus.MAX_ITERATIONS: "stopped at the iteration limit",
    QpStatus.MAX_TIME: "stopped at the time limit",
    QpStatus.NUMERICAL_ERROR: "the solver failed numerically",
    QpStatus.UNSOLVED: "not solved",
}

_SOLVER_NAMES = {
    # Clarabel (DefaultSolver status names)
    "Solved": QpStatus.SOLVED,
    "AlmostSolved": QpStatus.ALMOST_SOLVED,
    "PrimalInfeasible": QpStatus.PRIMAL_INFEASIBLE,
    "AlmostPrimalInfeasible": QpStatus.PRIMAL_INFEASIBLE,
    "DualInfeasible": QpStatus.DUAL_INFEASIBLE,
    "AlmostDualInfeasible": QpStatus.DUAL_INFEASIBLE,
    "MaxIterations": QpStatus.MAX_ITERATIONS,
    "MaxTime": QpStatus.MAX_TIME,
    "NumericalError": QpStatus.NUMERICAL_ERROR,
    "InsufficientProgress": QpStatus.NUMERICAL_ERROR,
    "Unsolved": QpStatus.UNSOLVED,
    # OSQP (info.status)
    "solved": QpStatus.SOLVED,
    "solved inaccurate": QpStatus.ALMOST_SOLVED,
    "primal infeasible": QpStatus.PRIMAL_INFEASIBLE,
    "primal infeasible inaccurate": QpStatus.PRIMAL_INFEASIBLE,
    "dual infeasible": QpStatus.DUAL_INFEASIBLE,
    "dual infeasible inaccurate": QpStatus.DUAL_INFEASIBLE,
    "maximum iterations reached": QpStatus.MAX_ITERATIONS,
    "run time limit reached": QpStatus.MAX_TIME,
    "unsolved": QpStatus.UNSOLVED,
}
