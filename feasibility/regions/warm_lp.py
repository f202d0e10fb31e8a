"""One LP held by HiGHS (highspy) across many objectives: min c^T x, lo <= A x <= hi, bounds.

The support LPs of a region differ only in their objective (the direction d); HiGHS keeps the
optimal basis between solves, so each new direction starts from the last vertex (a warm start:
a few simplex pivots instead of a cold solve through :func:`feasibility.lp.solve_lp`).
It holds the C++ binding ``highspy._Highs``: the Python class ``highspy.Highs`` writes HiGHS's
banner on stdout when it is built, which would break ``--json`` output.
"""

from __future__ import annotations

import highspy
import numpy as np
from scipy.sparse import csc_matrix

from feasibility.exceptions import SolverError

__all__ = ["WarmLp"]

_INF = highspy.kHighsInf


class WarmLp:
    """min c^T x s.t. row_lo <= A x <= row_hi, col_lo <= x <= col_hi; only c changes.

    Args:
        a: constraint matrix, shape (m, n) (dense; stored sparse).
        row_lo, row_hi: row bounds, shape (m,) (+-inf allowed).
        col_lo, col_hi: variable bounds, shape (n,) (+-inf allowed).

    Attributes:
        solves: number of solves so far.
    """

    def __init__(self, a: np.ndarray, row_lo: np.ndarray, row_hi: np.ndarray,
                 col_lo: np.ndarray, col_hi: np.ndarray) -> None:
        m, n = a.shape
        sparse = csc_matrix(a)
        lp = highspy.HighsLp()
        lp.num_col_, lp.num_row_ = n, m
        lp.col_cost_ = np.zeros(n)
        lp.col_lower_ = np.nan_to_num(col_lo, neginf=-_INF, posinf=_INF)
        lp.col_upper_ = np.nan_to_num(col_hi, neginf=-_INF, posinf=_INF)
        lp.row_lower_ = np.nan_to_num(row_lo, neginf=-_INF, posinf=_INF)
        lp.row_upper_ = np.nan_to_num(row_hi, neginf=-_INF, posinf=_INF)
        lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
        lp.a_matrix_.start_ = sparse.indptr
        lp.a_matrix_.index_ = sparse.indices
        lp.a_matrix_.value_ = sparse.data
        self._highs = highspy._Highs()  # type: ignore[attr-defined]  # the binding: highspy.Highs() prints a banner on stdout
        self._highs.setOptionValue("output_flag", False)  # noqa: FBT003 (a C++ binding)
        # a new objective keeps the last basis primal feasible: primal simplex, no presolve
        self._highs.setOptionValue("presolve", "off")
        self._highs.setOptionValue("simplex_strategy", 4)
        self._highs.passModel(lp)
        self._n = n
        self._all = np.arange(n, dtype=np.int32)
        self.solves = 0

    def solve(self, cost: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        """Minimise cost^T x; return (x (n,), row duals (m,)), or None if infeasible.

        Row duals follow HiGHS's sign convention (for a minimisation, <= 0 on a binding upper
        row bound, >= 0 on a binding lower one).

        Raises:
            SolverError: HiGHS ends in any state but optimal or infeasible.
        """
        highs = self._highs
        highs.changeColsCost(self._n, self._all, np.asarray(cost, dtype=float))
        highs.run()
        self.solves += 1
        status = highs.getModelStatus()
        if status == highspy.HighsModelStatus.kInfeasible:
            return None
        if status != highspy.HighsModelStatus.kOptimal:
            raise SolverError(f"HiGHS ended the support LP as {highs.modelStatusToString(status)}")
        solution = highs.getSolution()
        return np.array(solution.col_value), np.array(solution.row_dual)
