"""Optional OSQP adapter for the wrench QP (same interface as the Clarabel one; not the default).

OSQP is not a runtime dependency of stancelab: it comes with the bench (and dev) dependency
group, ``uv sync --group bench``.

OSQP (ADMM, warm-started from the previous step) is offered because it can be several times
faster per step; its answers are less exact (tolerances 1e-6 relative), which
``bench/bench_controller_step.py`` measures against Clarabel on the same runs.
:class:`OsqpDenseQp` mirrors :class:`~balance.control.clarabel_solver.ClarabelDenseQp`.
"""

from __future__ import annotations

import time

import numpy as np

from balance.control.clarabel_solver import QpSolution, dense_pattern_matrices
from balance.control.wrench_qp import WrenchQp
from balance.exceptions import QpSolverError

try:
    import osqp
except ModuleNotFoundError as exc:  # OSQP is in the bench and dev groups, not a runtime need
    raise QpSolverError("qp_solver 'osqp' needs OSQP: uv sync --group bench",
                        "ImportError") from exc

__all__ = ["OsqpDenseQp", "OsqpWrenchSolver"]

_SOLVED = {"solved", "solved inaccurate"}
_INFEASIBLE = {"primal infeasible", "primal infeasible inaccurate"}


class OsqpDenseQp:
    """min 1/2 x^T P x + q^T x  s.t.  A x <= b on one OSQP workspace (warm-started).

    The first `n_eq` rows of (a, b) are equalities (lower bound = upper bound).

    Raises:
        QpSolverError: OSQP rejects the data.
    """

    def __init__(self, p: np.ndarray, q: np.ndarray, a: np.ndarray, b: np.ndarray, *,
                 a_mask: np.ndarray | None = None, tolerance: float = 1e-6,
                 max_iter: int = 4000, p_mask: np.ndarray | None = None,
                 n_eq: int = 0) -> None:
        self.shape = (p.shape[0], a.shape[0])
        p_csc, a_csc, self._p_flat, self._a_entries = dense_pattern_matrices(p, a, a_mask,
                                                                             p_mask)
        self._solver = osqp.OSQP()
        self._n_eq = n_eq
        self._lower = np.full(a.shape[0], -np.inf)
        self._lower[:n_eq] = b[:n_eq]
        try:
            self._solver.setup(p_csc, np.array(q, float), a_csc, self._lower.copy(),
                               np.array(b, float), verbose=False, eps_abs=tolerance,
                               eps_rel=tolerance, max_iter=max_iter, polishing=False,
                               warm_starting=True)
        except (ValueError, TypeError) as exc:
            raise QpSolverError(f"OSQP rejected the wrench QP: {exc}", "SetupError") from exc
        self._fresh = True

    def update(self, p: np.ndarray | None, q: np.ndarray, a: np.ndarray | None,
               b: np.ndarray | None) -> None:
        """Replace the values (same shapes; `p`, `a` or `b` None: that part unchanged).

        The first call after construction is a no-op.
        """
        if self._fresh:
            self._fresh = False
            return
        if p is not None:
            self._solver.update(Px=p.ravel()[self._p_flat])
        data = {"q": q}
        if a is not None:
            data["Ax"] = a[self._a_entries]
        if b is not None:
            data["u"] = b
            if self._n_eq:
                self._lower[:self._n_eq] = b[:self._n_eq]
                data["l"] = self._lower
        self._solver.update(**data)

    def solve(self) -> tuple[np.ndarray | None, str, bool, int]:
        """Return (x or None, status, solved, iterations), warm-started from the last solve."""
        self._fresh = False
        result = self._solver.solve(raise_error=False)
        status = str(result.info.status)
        solved = status in _SOLVED
        return (np.array(result.x) if solved else None, status, solved, int(result.info.iter))

    @staticmethod
    def is_infeasible(status: str) -> bool:
        """Whether `status` certifies that the constraints have no solution."""
        return status in _INFEASIBLE


class OsqpWrenchSolver:
    """Solve a sequence of wrench QPs of one shape with one OSQP workspace (warm-started)."""

    def __init__(self, qp: WrenchQp, *, tolerance: float = 1e-6, max_iter: int = 4000) -> None:
        self._shape = (qp.p.shape[0], qp.a.shape[0])
        self._qp = OsqpDenseQp(qp.p, qp.q, qp.a, qp.b, tolerance=tolerance, max_iter=max_iter)

    def solve(self, qp: WrenchQp) -> QpSolution:
        """Update with `qp`'s values and solve (warm start from the last solution)."""
        if (qp.p.shape[0], qp.a.shape[0]) != self._shape:
            raise QpSolverError("the wrench QP changed shape; build a new solver", "ShapeChanged")
        start = time.perf_counter()
        self._qp.update(qp.p, qp.q, qp.a, qp.b)
        x, status, solved, iterations = self._qp.solve()
        return QpSolution(x if solved else np.full(qp.p.shape[0], np.nan), status, solved,
                          time.perf_counter() - start, iterations)
