"""Optional OSQP adapter for the wrench QP (same interface as the Clarabel one; not the default).

OSQP (ADMM, warm-started from the previous step) is offered because it can be several times
faster per step; its answers are less exact (tolerances 1e-6 relative), which
``bench/bench_controller_step.py`` measures against Clarabel on the same runs.
"""

from __future__ import annotations

import time

import numpy as np
import osqp
from scipy import sparse

from balance.control.clarabel_solver import QpSolution, _dense_upper_csc
from balance.control.wrench_qp import WrenchQp
from balance.exceptions import QpSolverError

__all__ = ["OsqpWrenchSolver"]


class OsqpWrenchSolver:
    """Solve a sequence of wrench QPs of one shape with one OSQP workspace (warm-started)."""

    def __init__(self, qp: WrenchQp, *, tolerance: float = 1e-6, max_iter: int = 4000) -> None:
        n, m = qp.p.shape[0], qp.a.shape[0]
        self._shape = (n, m)
        self._p_rows, self._p_cols, p_indices, p_indptr = _dense_upper_csc(n)
        p = sparse.csc_matrix((qp.p[self._p_rows, self._p_cols], p_indices, p_indptr),
                              shape=(n, n))
        a = sparse.csc_matrix((qp.a.ravel(order="F"), np.tile(np.arange(m), n),
                               np.arange(0, m * n + 1, m)), shape=(m, n))
        self._lower = np.full(m, -np.inf)
        self._solver = osqp.OSQP()
        try:
            self._solver.setup(p, qp.q.copy(), a, self._lower, qp.b.copy(), verbose=False,
                               eps_abs=tolerance, eps_rel=tolerance, max_iter=max_iter,
                               polishing=False, warm_starting=True)
        except Exception as exc:
            raise QpSolverError(f"OSQP rejected the wrench QP: {exc}", "SetupError") from exc
        self._fresh = True

    def solve(self, qp: WrenchQp) -> QpSolution:
        """Update with `qp`'s values and solve (warm start from the last solution)."""
        if (qp.p.shape[0], qp.a.shape[0]) != self._shape:
            raise QpSolverError("the wrench QP changed shape; build a new solver", "ShapeChanged")
        start = time.perf_counter()
        if not self._fresh:
            self._solver.update(Px=qp.p[self._p_rows, self._p_cols], q=qp.q,
                                Ax=qp.a.ravel(order="F"), u=qp.b)
        self._fresh = False
        result = self._solver.solve(raise_error=False)
        status = str(result.info.status)
        solved = status in ("solved", "solved inaccurate")
        x = np.array(result.x) if solved else np.full(qp.p.shape[0], np.nan)
        return QpSolution(x, status, solved, time.perf_counter() - start, int(result.info.iter))
