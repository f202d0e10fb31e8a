"""`FirstStepSolver`: the 1 kHz first-step problem on the last active set, KKT-certified.

Between two 1 ms steps the first-step problem's active set W (the contact rows (8.25) and
torque rows (8.27) at their bound) rarely changes, as the MCB's (:mod:`active_set_reuse`). With
W written as equalities the problem min 1/2 x^T P x + q^T x, A_W x = b_W has the KKT system

    [P  A_W^T] [x]   [-q ]
    [A_W  0  ] [y] = [b_W]

(14 + |W| unknowns on the V10 stance), solved directly. Its x is the first-step problem's
minimiser when every row outside W holds (A x <= b + `primal_tolerance`) and every multiplier
y_i >= -`dual_tolerance` (stationarity and complementarity hold by construction; P > 0, so the
KKT point is unique): the same solution, not an approximation. Otherwise (a contact reaching a
friction edge, a joint reaching its limit, a first solve) Clarabel solves the problem
(:class:`ClarabelDenseQp`, as :class:`CqpMpcSolver`), and the rows of its solution within
`active_tolerance` of their bound are the next W.
"""

from __future__ import annotations

import time

import numpy as np

from balance.control.clarabel_solver import ClarabelDenseQp, ClarabelOptions
from balance.control.cqp_mpc import CqpMpcProblem, MpcSolution, solution_of
from balance.exceptions import QpSolverError

__all__ = ["FirstStepSolver"]


class FirstStepSolver:
    """Solve first-step problems of one shape: the last active set first, Clarabel otherwise.

    Args:
        problem: the first problem (the shape; Clarabel's solver is built on it).
        options: Clarabel's settings for the fallback.
        primal_tolerance: violation of a unit row [N, N·m] that refuses the certificate.
        dual_tolerance: how negative a multiplier on W (scaled cost per unit row) may be.
        active_tolerance: slack of a unit row below which Clarabel's row is active.

    Attributes:
        attempts: solves that tried a working set; certified: those certified (the others
            fell back to Clarabel).
    """

    def __init__(self, problem: CqpMpcProblem, options: ClarabelOptions, *,
                 primal_tolerance: float = 1e-7, dual_tolerance: float = 1e-9,
                 active_tolerance: float = 1e-3) -> None:
        self._shape = (problem.p.shape, problem.a.shape)
        self._qp = ClarabelDenseQp(problem.p, problem.q, problem.a, problem.b,
                                   a_mask=problem.a_mask, options=options)
        self.primal_tolerance = float(primal_tolerance)
        self.dual_tolerance = float(dual_tolerance)
        self.active_tolerance = float(active_tolerance)
        self._n = problem.n_variables
        self._working: np.ndarray | None = None
        self._kkt: np.ndarray | None = None
        self._rhs: np.ndarray | None = None
        self.attempts = 0
        self.certified = 0

    def _set_working(self, problem: CqpMpcProblem, x: np.ndarray) -> None:
        """Take W from Clarabel's solution x: the rows at their bound that bind.

        A row is in W when within `active_tolerance` of its bound and its multiplier exceeds its
        slack (an interior point has slack * multiplier ~ mu: one of the two is small); one
        that touches its bound without binding stays out (on W its multiplier would come out
        at -0 and refuse the certificate).
        """
        dual = np.asarray(self._qp.dual())
        slack = problem.b - problem.a @ x
        working = np.flatnonzero((slack < self.active_tolerance) & (dual > slack))
        self._set(working)

    def _set(self, working: np.ndarray) -> None:
        """Make `working` the working set W and size the KKT buffers for it."""
        if working.size > self._n:  # degenerate: more active rows than variables
            self._working = None
            return
        self._working = working
        size = self._n + working.size
        self._kkt = np.zeros((size, size))
        self._rhs = np.zeros(size)

    def _certified(self, problem: CqpMpcProblem) -> np.ndarray | None:
        """Return the minimiser on the working set if it is the problem's, else None.

        Rows of W whose multiplier comes out negative are released and the KKT system solved
        once more.
        """
        for attempt in range(2):
            n, working, kkt, rhs = self._n, self._working, self._kkt, self._rhs
            a_w = problem.a[working]
            kkt[:n, :n] = problem.p
            kkt[:n, n:] = a_w.T
            kkt[n:, :n] = a_w
            rhs[:n] = -problem.q
            rhs[n:] = problem.b[working]
            try:
                solution = np.linalg.solve(kkt, rhs)
            except np.linalg.LinAlgError:  # the working rows are dependent
                return None
            x, y = solution[:n], solution[n:]
            if y.size and y.min() < -self.dual_tolerance:
                if attempt:
                    return None
                self._set(working[y >= -self.dual_tolerance])
                continue
            if np.max(problem.a @ x - problem.b) > self.primal_tolerance:
                return None
            return x
        return None

    def solve(self, problem: CqpMpcProblem) -> MpcSolution:
        """Return the solution of `problem` (the first's shape).

        Never raises on infeasibility (Clarabel's status then).
        """
        if (problem.p.shape, problem.a.shape) != self._shape:
            raise QpSolverError("the first-step problem changed shape; build a new solver",
                                "ShapeChanged")
        start = time.perf_counter()
        if self._working is not None:
            self.attempts += 1
            x = self._certified(problem)
            if x is not None:
                self.certified += 1
                return solution_of(problem, x, "Solved", 0, time.perf_counter() - start)
        self._qp.update(problem.p, problem.q, problem.a, problem.b)
        x, status, solved, iterations = self._qp.solve()
        if solved:
            self._set_working(problem, x)
        else:
            self._working = None
        return solution_of(problem, x if solved else None, status, iterations,
                           time.perf_counter() - start)
