"""Linear programs on HiGHS through highspy: the one place :mod:`feasibility` calls an LP solver.

The problem is passed to HiGHS exactly as :func:`scipy.optimize.linprog` (method "highs") passes
it (rows ``-inf <= A_ub x <= b_ub`` and ``b_eq <= A_eq x <= b_eq``, one column-wise matrix, dual
simplex, presolve on), so :mod:`feasibility` needs no scipy (docs/start-up.md); the tests
compare the two on the same problems.
"""

from __future__ import annotations

import enum
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import highspy
import numpy as np
import numpy.typing as npt

from feasibility.csc import dense_to_csc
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


_HIGHS_STATUS = {
    highspy.HighsModelStatus.kOptimal: LpStatus.OPTIMAL,
    highspy.HighsModelStatus.kInfeasible: LpStatus.INFEASIBLE,
    highspy.HighsModelStatus.kUnbounded: LpStatus.UNBOUNDED,
}


Bounds = Sequence[tuple[float | None, float | None]] | tuple[float | None, float | None]


def _column_bounds(bounds: Bounds, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper) of the n variables from linprog-style bounds (None: unbounded)."""
    pairs = [bounds] * n if isinstance(bounds, tuple) else list(bounds)
    if len(pairs) != n:
        raise SolverError(f"HiGHS rejected the LP: {len(pairs)} bounds for {n} variables")
    lower = np.array([-np.inf if lo is None else lo for lo, _ in pairs], dtype=float)
    upper = np.array([np.inf if hi is None else hi for _, hi in pairs], dtype=float)
    return lower, upper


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
        SolverError: when HiGHS rejects the LP or stops for any other reason (iteration limit,
            numerical trouble, "unbounded or infeasible" undecided).
    """
    c_arr = np.asarray(c, dtype=float).ravel()
    n = c_arr.size
    rows, lower_rows, upper_rows = [], [], []
    n_ub = 0
    if A_ub is not None and np.size(A_ub):
        a_ub = np.asarray(A_ub, dtype=float).reshape(-1, n)
        rhs = np.asarray(b_ub, dtype=float).ravel()
        n_ub = a_ub.shape[0]
        rows.append(a_ub)
        lower_rows.append(np.full(n_ub, -np.inf))
        upper_rows.append(rhs)
    if A_eq is not None and np.size(A_eq):
        a_eq = np.asarray(A_eq, dtype=float).reshape(-1, n)
        rhs = np.asarray(b_eq, dtype=float).ravel()
        rows.append(a_eq)
        lower_rows.append(rhs)
        upper_rows.append(rhs)
    a = np.vstack(rows) if rows else np.zeros((0, n))
    row_lower = np.concatenate(lower_rows) if rows else np.zeros(0)
    row_upper = np.concatenate(upper_rows) if rows else np.zeros(0)
    if row_upper.shape[0] != a.shape[0]:
        raise SolverError(f"HiGHS rejected the LP: {a.shape[0]} rows but {row_upper.shape[0]} "
                          "right-hand sides")
    col_lower, col_upper = _column_bounds(bounds, n)
    highs = _solved_highs(c_arr, a, row_lower, row_upper, col_lower, col_upper)
    model_status = highs.getModelStatus()
    status = _HIGHS_STATUS.get(model_status)
    if status is None:
        raise SolverError(f"HiGHS failed (status {int(model_status)}): "
                          f"{highs.modelStatusToString(model_status)}")
    if status is not LpStatus.OPTIMAL:
        return LpResult(status=status, x=None, objective=None)
    solution = highs.getSolution()
    duals = np.array(solution.row_dual[:n_ub], dtype=float) if n_ub else None
    return LpResult(status=status, x=np.array(solution.col_value, dtype=float),
                    objective=float(highs.getInfo().objective_function_value),
                    ineq_duals=duals)


def _solved_highs(c: np.ndarray, a: np.ndarray, row_lower: np.ndarray, row_upper: np.ndarray,
                  col_lower: np.ndarray, col_upper: np.ndarray) -> Any:
    """Pass the LP to a fresh, silent HiGHS (dual simplex, as linprog) and run it."""
    csc = dense_to_csc(a)
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = int(c.size), int(a.shape[0])
    lp.col_cost_, lp.col_lower_, lp.col_upper_ = c, col_lower, col_upper
    lp.row_lower_, lp.row_upper_ = row_lower, row_upper
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.num_col_, lp.a_matrix_.num_row_ = lp.num_col_, lp.num_row_
    lp.a_matrix_.start_, lp.a_matrix_.index_ = csc.indptr, csc.indices
    lp.a_matrix_.value_ = csc.data
    highs = highspy._Highs()  # type: ignore[attr-defined]  # the bare solver: highspy.Highs adds callbacks we do not use
    highs.setOptionValue("output_flag", False)  # noqa: FBT003 (a positional-only binding)
    highs.setOptionValue("simplex_strategy", 1)  # dual simplex, as scipy's linprog asks
    if highs.passModel(lp) == highspy.HighsStatus.kError:
        raise SolverError("HiGHS rejected the LP (inconsistent model data)")
    if highs.run() == highspy.HighsStatus.kError:
        raise SolverError(f"HiGHS failed: {highs.modelStatusToString(highs.getModelStatus())}")
    return highs
