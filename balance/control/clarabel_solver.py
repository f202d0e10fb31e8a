"""Clarabel adapter for the wrench QP: built once with a fixed dense pattern, updated each step.

Clarabel keeps its factorisation structure when only the values of P, q, A and b change
(``solver.update``; presolve off and no dropped structural zeros). P's upper triangle and A are
stored with every entry explicit so that the sparsity pattern never changes between steps.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import clarabel
import numpy as np
from scipy import sparse

from balance.control.wrench_qp import WrenchQp
from balance.exceptions import QpSolverError

__all__ = ["ClarabelWrenchSolver", "QpSolution"]

_SOLVED = {"Solved", "AlmostSolved"}


@dataclass(frozen=True)
class QpSolution:
    """One solve.

    Attributes:
        x: the wrenches F (6 psi,) [N, N·m] (NaN when not solved).
        status: Clarabel's status name ("Solved", "PrimalInfeasible", ...).
        solved: status is Solved or AlmostSolved.
        solve_time: wall time of update + solve [s].
        iterations: interior-point iterations.
    """

    x: np.ndarray
    status: str
    solved: bool
    solve_time: float
    iterations: int


def _dense_upper_csc(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    rows = np.concatenate([np.arange(j + 1) for j in range(n)])
    cols = np.concatenate([np.full(j + 1, j) for j in range(n)])
    indptr = np.concatenate([[0], np.cumsum(np.arange(1, n + 1))])
    return rows, cols, rows.astype(np.int64), indptr.astype(np.int64)


class ClarabelWrenchSolver:
    """Solve a sequence of wrench QPs of one shape with one Clarabel solver.

    Raises:
        QpSolverError: on construction when Clarabel rejects the data, or when a later QP has
            another shape.
    """

    def __init__(self, qp: WrenchQp, *, max_iter: int = 50, tolerance: float = 1e-9) -> None:
        n = qp.p.shape[0]
        m = qp.a.shape[0]
        self._shape = (n, m, qp.cone_sizes)
        self._p_rows, self._p_cols, p_indices, p_indptr = _dense_upper_csc(n)
        p = sparse.csc_matrix((qp.p[self._p_rows, self._p_cols], p_indices, p_indptr),
                              shape=(n, n))
        a_indices = np.tile(np.arange(m, dtype=np.int64), n)
        a_indptr = np.arange(0, m * n + 1, m, dtype=np.int64)
        a = sparse.csc_matrix((qp.a.ravel(order="F"), a_indices, a_indptr), shape=(m, n))
        settings = clarabel.DefaultSettings()
        settings.verbose = False
        settings.presolve_enable = False
        settings.input_sparse_dropzeros = False
        settings.max_iter = max_iter
        settings.tol_gap_abs = tolerance
        settings.tol_gap_rel = tolerance
        settings.tol_feas = tolerance
        cones = [clarabel.NonnegativeConeT(size) for size in qp.cone_sizes]
        try:
            self._solver = clarabel.DefaultSolver(p, qp.q.copy(), a, qp.b.copy(), cones, settings)
        except BaseException as exc:  # Rust panics surface as BaseException subclasses
            raise QpSolverError(f"Clarabel rejected the wrench QP: {exc}", "SetupError") from exc
        self._fresh = True

    def solve(self, qp: WrenchQp) -> QpSolution:
        """Update the solver with `qp`'s values and solve; never raises on infeasibility."""
        if (qp.p.shape[0], qp.a.shape[0], qp.cone_sizes) != self._shape:
            raise QpSolverError("the wrench QP changed shape; build a new solver", "ShapeChanged")
        start = time.perf_counter()
        if not self._fresh:
            try:
                self._solver.update(P=qp.p[self._p_rows, self._p_cols], q=qp.q,
                                    A=qp.a.ravel(order="F"), b=qp.b)
            except BaseException as exc:
                raise QpSolverError(f"Clarabel update failed: {exc}", "UpdateError") from exc
        self._fresh = False
        try:
            solution = self._solver.solve()
        except BaseException as exc:
            raise QpSolverError(f"Clarabel failed: {exc}", "Panic") from exc
        elapsed = time.perf_counter() - start
        status = str(solution.status).split(".")[-1]
        solved = status in _SOLVED
        x = np.array(solution.x) if solved else np.full(qp.p.shape[0], np.nan)
        return QpSolution(x, status, solved, elapsed, int(solution.iterations))
