"""Clarabel adapter for the wrench QP: built once with a fixed dense pattern, updated each step.

Clarabel keeps its factorisation structure when only the values of P, q, A and b change
(``solver.update`` with the data vectors; presolve off and no dropped structural zeros). P's
upper triangle and A are stored with every entry explicit so that the sparsity pattern never
changes between steps. :class:`ClarabelDenseQp` is that solver on plain dense arrays (used by
the reduced cQP); :class:`ClarabelWrenchSolver` is it on a :class:`WrenchQp` (the reference
formulation).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import clarabel
import numpy as np
from scipy import sparse

from balance.control.wrench_qp import WrenchQp
from balance.exceptions import QpSolverError
from feasibility.clarabel_errors import clarabel_errors

__all__ = ["ClarabelDenseQp", "ClarabelOptions", "ClarabelWrenchSolver", "QpSolution"]

_SOLVED = {"Solved", "AlmostSolved"}
_INFEASIBLE = {"PrimalInfeasible", "AlmostPrimalInfeasible"}


@dataclass(slots=True)  # one per 1 kHz step: not frozen, which costs ~2 us to build
class QpSolution:
    """One solve.

    Attributes:
        x: the wrenches F (6 psi,) [N, N·m] (NaN when not solved); the reduced cQP's
            variables for its solvers.
        status: Clarabel's status name ("Solved", "PrimalInfeasible", ...).
        solved: status is Solved or AlmostSolved.
        solve_time: wall time of update + solve [s].
        iterations: interior-point iterations (summed over the solves of one step).
        wrenches: for a reduced solution, F = T x + F0 (6 psi,) world axes, formed by the
            solver for its checks (None when not solved or not a reduced solution).
    """

    x: np.ndarray
    status: str
    solved: bool
    solve_time: float
    iterations: int
    wrenches: np.ndarray | None = None


@dataclass(frozen=True, kw_only=True)
class ClarabelOptions:
    """Clarabel settings of one wrench-QP solver.

    Attributes:
        tolerance: tol_gap_abs = tol_gap_rel = tol_feas (Clarabel's, on its scaled problem).
        max_iter: interior-point iteration limit.
        equilibrate: Ruiz equilibration, computed once on the first problem and kept by every
            update.
        iterative_refinement: refine each KKT solve.
        max_step_fraction: the fraction of the step to the cone boundary taken (Clarabel's
            default 0.99).
    """

    tolerance: float = 1e-9
    max_iter: int = 50
    equilibrate: bool = True
    iterative_refinement: bool = True
    max_step_fraction: float = 0.99

    def settings(self) -> clarabel.DefaultSettings:
        """Return Clarabel's settings object (presolve off, structural zeros kept: updatable)."""
        settings = clarabel.DefaultSettings()
        settings.verbose = False
        settings.presolve_enable = False
        settings.input_sparse_dropzeros = False
        settings.max_iter = self.max_iter
        settings.tol_gap_abs = self.tolerance
        settings.tol_gap_rel = self.tolerance
        settings.tol_feas = self.tolerance
        settings.equilibrate_enable = self.equilibrate
        settings.iterative_refinement_enable = self.iterative_refinement
        settings.max_step_fraction = self.max_step_fraction
        return settings


def _masked_csc(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return (rows, cols, indptr) of `mask`'s entries in CSC order (by column, then row)."""
    cols, rows = np.nonzero(mask.T)
    indptr = np.concatenate([[0], np.cumsum(mask.sum(axis=0))]).astype(np.int64)
    return rows, cols, indptr


def dense_pattern_matrices(p: np.ndarray, a: np.ndarray, a_mask: np.ndarray | None = None,
                           p_mask: np.ndarray | None = None
                           ) -> tuple[sparse.csc_matrix, sparse.csc_matrix,
                                      np.ndarray, tuple[np.ndarray, np.ndarray]]:
    """Return triu(P) and A as CSC with fixed patterns, and where their data come from.

    P's pattern is the upper triangle of `p_mask` (the whole upper triangle when None), A's is
    `a_mask` (every entry when None), entries outside them being zero in every problem of the
    sequence. Returns (P, A, flat indices of P's data in ``p.ravel()``, (rows, cols) of A's data
    in `a`), each in CSC order.
    """
    n, m = p.shape[0], a.shape[0]
    upper = np.triu(np.ones((n, n), dtype=bool) if p_mask is None
                    else np.asarray(p_mask, dtype=bool))
    rows, cols, p_indptr = _masked_csc(upper)
    flat = rows * n + cols
    p_csc = sparse.csc_matrix((p.ravel()[flat], rows.astype(np.int64), p_indptr), shape=(n, n))
    mask = np.ones((m, n), dtype=bool) if a_mask is None else np.asarray(a_mask, dtype=bool)
    a_rows, a_cols, indptr = _masked_csc(mask)
    a_csc = sparse.csc_matrix((a[a_rows, a_cols], a_rows.astype(np.int64), indptr),
                              shape=(m, n))
    return p_csc, a_csc, flat, (a_rows, a_cols)


class ClarabelDenseQp:
    """min 1/2 x^T P x + q^T x  s.t.  A_eq x = b_eq, A x <= b, on one Clarabel solver.

    The shape and the sparsity patterns are fixed.

    Args:
        p, q, a, b: the first problem (dense; P symmetric); the first `n_eq` rows of (a, b) are
            the equalities (A_eq, b_eq). Its values set Clarabel's equilibration, which later
            updates keep.
        a_mask: A's structural nonzeros (m, n) bool (default: all); entries outside it must
            stay zero in every update.
        p_mask: P's structural nonzeros (n, n) bool, symmetric (default: all), likewise.
        n_eq: number of equality rows (Clarabel's zero cone).
        options: Clarabel's settings (default: :class:`ClarabelOptions`, the robust ones).

    Raises:
        QpSolverError: Clarabel rejects the data (on construction or update).
    """

    def __init__(self, p: np.ndarray, q: np.ndarray, a: np.ndarray, b: np.ndarray, *,
                 a_mask: np.ndarray | None = None, options: ClarabelOptions | None = None,
                 p_mask: np.ndarray | None = None, n_eq: int = 0) -> None:
        self.shape = (p.shape[0], a.shape[0])
        p_csc, a_csc, self._p_flat, (a_rows, a_cols) = dense_pattern_matrices(p, a, a_mask,
                                                                               p_mask)
        self._a_flat = a_rows * a.shape[1] + a_cols  # A's data as a.take(_a_flat), C order
        settings = (options or ClarabelOptions()).settings()
        cones = [clarabel.ZeroConeT(n_eq)] if n_eq else []
        cones.append(clarabel.NonnegativeConeT(a.shape[0] - n_eq))
        with clarabel_errors(lambda exc: QpSolverError(
                f"Clarabel rejected the wrench QP: {exc}", "SetupError")):
            self._solver = clarabel.DefaultSolver(p_csc, np.array(q, float), a_csc,
                                                  np.array(b, float), cones, settings)
        self._fresh = True

    def update(self, p: np.ndarray | None, q: np.ndarray, a: np.ndarray | None,
               b: np.ndarray | None) -> None:
        """Replace the values (same shapes; `p`, `a` or `b` None: that part unchanged).

        The first call after construction is a no-op. Only what changes is passed on: an
        update of A alone costs Clarabel a third of a full one (bench/README.md).
        """
        if self._fresh:
            self._fresh = False
            return
        # Python lists: clarabel's bindings read them ~2 times faster than numpy arrays
        data = {"q": q.tolist()}
        if p is not None:
            data["P"] = p.take(self._p_flat).tolist()
        if a is not None:
            data["A"] = a.take(self._a_flat).tolist()
        if b is not None:
            data["b"] = b.tolist()
        with clarabel_errors(lambda exc: QpSolverError(f"Clarabel update failed: {exc}",
                                                       "UpdateError")):
            self._solver.update(**data)

    def solve(self) -> tuple[np.ndarray | None, str, bool, int]:
        """Return (x or None, status name, solved, iterations); never raises on infeasibility.

        ``solved`` is False for every status but Solved / AlmostSolved; the status names
        PrimalInfeasible when the constraints contradict each other.
        """
        self._fresh = False
        with clarabel_errors(lambda exc: QpSolverError(f"Clarabel failed: {exc}", "Panic")):
            solution = self._solver.solve()
        self._solution = solution
        status = str(solution.status).split(".")[-1]
        solved = status in _SOLVED
        return (np.array(solution.x) if solved else None, status, solved,
                int(solution.iterations))

    def dual(self) -> list[float]:
        """Return the last solve's multipliers z (m floats), one per row of A (Clarabel's sign).

        Clarabel writes the rows as A x + s = b, s in the cone, with the stationarity
        P x + q + A^T z = 0: z >= 0 on the inequality rows at an optimum, free on the
        equalities. Clarabel's own list (its few entries are read faster than an array's).
        """
        return self._solution.z

    @staticmethod
    def is_infeasible(status: str) -> bool:
        """Whether `status` certifies that the constraints have no solution."""
        return status in _INFEASIBLE


class ClarabelWrenchSolver:
    """Solve a sequence of wrench QPs of one shape with one Clarabel solver.

    Raises:
        QpSolverError: on construction when Clarabel rejects the data, or when a later QP has
            another shape.
    """

    def __init__(self, qp: WrenchQp, *, max_iter: int = 50, tolerance: float = 1e-9) -> None:
        self._shape = (qp.p.shape[0], qp.a.shape[0], qp.cone_sizes)
        self._qp = ClarabelDenseQp(qp.p, qp.q, qp.a, qp.b,
                                   options=ClarabelOptions(tolerance=tolerance,
                                                           max_iter=max_iter))

    def solve(self, qp: WrenchQp) -> QpSolution:
        """Update the solver with `qp`'s values and solve; never raises on infeasibility."""
        if (qp.p.shape[0], qp.a.shape[0], qp.cone_sizes) != self._shape:
            raise QpSolverError("the wrench QP changed shape; build a new solver", "ShapeChanged")
        start = time.perf_counter()
        self._qp.update(qp.p, qp.q, qp.a, qp.b)
        x, status, solved, iterations = self._qp.solve()
        elapsed = time.perf_counter() - start
        return QpSolution(x if solved else np.full(qp.p.shape[0], np.nan), status, solved,
                          elapsed, iterations)
