"""Linear programs on scipy's HiGHS: the only caller of :func:`scipy.optimize.linprog`."""

from __future__ import annotations

import enum
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.optimize import linprog

from feasibility.exceptions import SolverError

__all__ = ["LpResult", "LpStatus", "solve_lp"]


class LpStatus(enum.Enum):
    """Outcome of an LP."""

    OPTIMAL = "optimal"
    INFEASIBLE = "infeasible"
    UNBOUNDED = "unbounded"


@dataclass(frozen=True)
class LpResult:
    """Result of :func:`solve_lp`.

    Attributes:
        status: the outcome.
        x: primal solution, shape (n,), or None unless OPTIMAL.
        objective: optimal value of c^T x, or None unless OPTIMAL.
        ineq_duals: marginals of the inequality rows (<= 0 for binding rows in HiGHS's sign
            convention), shape (m,), or None.
    """

    status: LpStatus
    x: np.ndarray | None
    objective: float | None
    ineq_duals: np.ndarray | None = None

    def solution(self) -> np.ndarray:
        """The primal solution x, shape (n,), of an OPTIMAL result.

        Raises:
            SolverError: the LP is infeasible or unbounded: there is no solution to read.
        """
        if self.x is None:
            raise SolverError(f"the LP is {self.status.value}: it has no solution")
        return self.x

    def optimum(self) -> float:
        """The optimal value c^T x of an OPTIMAL result.

        Raises:
            SolverError: the LP is infeasible or unbounded.
        """
        if self.objective is None:
            raise SolverError(f"the LP is {self.status.value}: it has no optimum")
        return self.objective


_HIGHS_STATUS = {0: LpStatus.OPTIMAL, 2: LpStatus.INFEASIBLE, 3: LpStatus.UNBOUNDED}


def solve_lp(
    c: npt.ArrayLike,
    *,
    A_ub: npt.ArrayLike | None = None,  # noqa: N803 (standard LP notation)
    b_ub: npt.ArrayLike | None = None,
    A_eq: npt.ArrayLike | None = None,  # noqa: N803
    b_eq: npt.ArrayLike | None = None,
    bounds: Sequence[tuple[float | None, float | None]] | tuple[float | None, float | None] = (
        None,
        None,
    ),
) -> LpResult:
    """Minimise c^T x subject to A_ub x <= b_ub, A_eq x = b_eq and bounds, with HiGHS.

    Variables are free by default (unlike scipy's default x >= 0).

    Returns:
        An :class:`LpResult`; the status distinguishes optimal, infeasible and unbounded.

    Raises:
        SolverError: when HiGHS stops for any other reason (iteration limit, numerical trouble).
    """
    c_arr = np.asarray(c, dtype=float)
    kwargs = {}
    if A_ub is not None and np.size(A_ub):
        kwargs["A_ub"] = np.asarray(A_ub, dtype=float)
        kwargs["b_ub"] = np.asarray(b_ub, dtype=float)
    if A_eq is not None and np.size(A_eq):
        kwargs["A_eq"] = np.asarray(A_eq, dtype=float)
        kwargs["b_eq"] = np.asarray(b_eq, dtype=float)
    try:
        res = linprog(c_arr, bounds=bounds, method="highs", **kwargs)
    except ValueError as exc:  # scipy raises ValueError on malformed input
        raise SolverError(f"HiGHS rejected the LP: {exc}") from exc
    status = _HIGHS_STATUS.get(res.status)
    if status is None:
        raise SolverError(f"HiGHS failed (status {res.status}): {res.message}")
    if status is not LpStatus.OPTIMAL:
        return LpResult(status=status, x=None, objective=None)
    duals = None
    if "A_ub" in kwargs and getattr(res, "ineqlin", None) is not None:
        duals = np.asarray(res.ineqlin.marginals, dtype=float)
    return LpResult(status=status, x=np.asarray(res.x, dtype=float), objective=float(res.fun),
                    ineq_duals=duals)
