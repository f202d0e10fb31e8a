"""The locked-inertia cQP-MPC (thesis 8.2, (8.23)-(8.27)): a typed problem, its builder, its solver.

Condensed over the horizon with the prediction (8.22) of :mod:`locked_inertia_model`:

    min 1/2 d_zeta^T Q_zeta d_zeta + 1/2 d_u^T Q_u d_u                          (8.23)-(8.24)
    d_zeta = zeta_s - zeta_d,  d_u = u - u_d (u_d: the default distribution of every step)
    A_i F_i[l] <= b_i  (every support, every predicted step)                  (8.25)-(8.26)
    |J'^T F[0]| <= tau_max  (first step only)                                 (8.27)

Each support wrench is written in the reduced coordinates of the MCB's cQP
(:class:`~balance.control.support_reduction.SupportReduction`, world axes
F_i = blkdiag(R_i, R_i)(N_i z_i + o_i)): a frictionless point contact's equalities hold exactly
and the rows A_i N_i z <= b_i - A_i o_i are the MCB's. The tracking cost is formed once on the
stacked resultants W_s (:func:`tracking_cost`), which the reduced variant
(:mod:`reduced_cqp_mpc`) shares. :class:`CqpMpcSolver` is the MCB's Clarabel adapter
(:class:`~balance.control.clarabel_solver.ClarabelDenseQp`) on these problems.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from balance.control.clarabel_solver import ClarabelDenseQp, ClarabelOptions
from balance.control.locked_inertia_model import Prediction
from balance.control.support_reduction import SupportReduction
from balance.exceptions import QpSolverError

__all__ = ["CqpMpcProblem", "CqpMpcSolver", "MpcSolution", "SupportWrenchBasis",
           "build_cqp_mpc", "tracking_cost", "unit_rows"]


@dataclass(frozen=True)
class SupportWrenchBasis:
    """F = T z + F0 (6 psi,) world axes about each frame, for the supports at their poses.

    Attributes:
        transform: T (6 psi, k), block diagonal blkdiag(R_i, R_i) N_i.
        offset: F0 (6 psi,).
        a: the contact rows on z (r, k), block diagonal, unit-norm rows.
        b: (r,).
    """

    transform: np.ndarray
    offset: np.ndarray
    a: np.ndarray
    b: np.ndarray

    @classmethod
    def at(cls, reductions: Sequence[SupportReduction], rotations: np.ndarray
           ) -> SupportWrenchBasis:
        """Build from the supports' reductions and their rotations R_i (psi, 3, 3)."""
        psi = len(reductions)
        k = sum(r.size for r in reductions)
        transform = np.zeros((6 * psi, k))
        offset = np.zeros(6 * psi)
        a_rows = [r.a for r in reductions]
        a = np.zeros((sum(x.shape[0] for x in a_rows), k))
        col = row = 0
        for i, red in enumerate(reductions):
            e = np.zeros((6, 6))
            e[:3, :3] = e[3:, 3:] = rotations[i]
            transform[6 * i:6 * i + 6, col:col + red.size] = e @ red.basis
            offset[6 * i:6 * i + 6] = e @ red.offset
            a[row:row + red.a.shape[0], col:col + red.size] = red.a
            row += red.a.shape[0]
            col += red.size
        b = np.concatenate([r.b for r in reductions])
        a, b = unit_rows(a, b)
        return cls(transform, offset, a, b)

    @property
    def size(self) -> int:
        """k, the reduced coordinates of one step."""
        return self.transform.shape[1]


def unit_rows(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return (A, b) with each row of A scaled to unit norm (zero rows kept)."""
    norms = np.linalg.norm(a, axis=1)
    norms[norms == 0.0] = 1.0
    return a / norms[:, None], b / norms


@dataclass(frozen=True)
class CqpMpcProblem:
    """min 1/2 x^T P x + q^T x  s.t.  A x <= b: one cQP-MPC instance (full or reduced).

    Attributes:
        p, q: the cost, already multiplied by `cost_scale` (the same minimiser).
        a, b: the rows, unit-norm; the first `n_eq` are equalities.
        a_mask: A's structural nonzeros (the same for every instance of one shape).
        n_eq: equality rows.
        basis: the first step's F = T z + F0.
        layout: "full" (x = z[0..N-1], every step's distribution) or "reduced"
            (x = (z[0], W[1..N-1]), resultants at the CoM after the first step).
        tracking_map: (B_x, e): zeta_s - zeta_d = B_x x + e.
        zeta_target: zeta_d (12 N,).
        resultant_map: (S, w0): W_s = S x + w0 (6 N,), the predicted resultants at the CoM.
        cost_scale: the factor applied to the cost.
        row_labels: per row, "<support>@<step>", "tau_max+/-", "P(A,b)@<step>".
    """

    p: np.ndarray
    q: np.ndarray
    a: np.ndarray
    b: np.ndarray
    a_mask: np.ndarray
    n_eq: int
    basis: SupportWrenchBasis
    layout: str
    tracking_map: tuple[np.ndarray, np.ndarray]
    zeta_target: np.ndarray
    resultant_map: tuple[np.ndarray, np.ndarray]
    cost_scale: float
    row_labels: tuple[str, ...]

    @property
    def n_variables(self) -> int:
        """The number of decision variables."""
        return self.p.shape[0]

    @property
    def horizon(self) -> int:
        """N."""
        return self.tracking_map[0].shape[0] // 12

    def step_wrenches(self, x: np.ndarray) -> np.ndarray | None:
        """Return every predicted step's support wrenches (N, 6 psi) (full layout; else None)."""
        if self.layout != "full":
            return None
        k = self.basis.size
        z = x.reshape(self.horizon, k)
        return z @ self.basis.transform.T + self.basis.offset


@dataclass(frozen=True)
class MpcSolution:
    """One cQP-MPC solve.

    Attributes:
        first_wrenches: F[0] (6 psi,) [N, N·m] world axes about each frame (NaN if unsolved).
        step_wrenches: every step's (N, 6 psi) (full layout) or None (reduced).
        resultants: W_s (N, 6) at the CoM, world axes.
        states: predicted zeta[1..N] (N, 12).
        status, solved, iterations: Clarabel's; solve_time: update + solve [s].
    """

    first_wrenches: np.ndarray
    step_wrenches: np.ndarray | None
    resultants: np.ndarray
    states: np.ndarray
    status: str
    solved: bool
    iterations: int
    solve_time: float


def tracking_cost(prediction: Prediction, zeta: np.ndarray, zeta_target: np.ndarray,
                  q_zeta: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return (B_s, e0, Q_zeta) with d_zeta = B_s W_s + e0 (8.22)-(8.23).

    `zeta_target` (N, 12) and `q_zeta` (12,) (every step) or (N, 12).
    """
    n = prediction.horizon
    e0 = prediction.a_s @ zeta + prediction.c_s - np.asarray(zeta_target, float).reshape(-1)
    q = np.broadcast_to(np.asarray(q_zeta, float), (n, 12)).reshape(-1)
    return prediction.b_s, e0, q


def condensed_cost(b_x: np.ndarray, e: np.ndarray, q_zeta: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Return (P, q) of 1/2 (B x + e)^T diag(q_zeta) (B x + e)."""
    weighted = b_x * q_zeta[:, None]
    return b_x.T @ weighted, weighted.T @ e


def regulariser(basis: SupportWrenchBasis, q_u: np.ndarray, defaults: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray]:
    """Return (H, h) of 1/2 (T z + F0 - F_def)^T diag(q_u) (...) per step: H (k, k), h (n, k).

    `defaults` F_def (n, 6 psi), one row per step.
    """
    t = basis.transform
    h_mat = t.T @ (t * q_u[:, None])
    h = ((basis.offset - np.atleast_2d(defaults)) * q_u) @ t
    return h_mat, h


def torque_rows(basis: SupportWrenchBasis, joint_jacobian: np.ndarray, tau_max: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray]:
    """Return the rows of |-J'^T (T z + F0)| <= tau_max on z (2 n, k) (8.27), unit-norm."""
    m = joint_jacobian.T @ basis.transform
    tau0 = joint_jacobian.T @ basis.offset
    return unit_rows(np.vstack([-m, m]), np.concatenate([tau_max + tau0, tau_max - tau0]))


def build_cqp_mpc(*, prediction: Prediction, zeta: np.ndarray, zeta_target: np.ndarray,
                  q_zeta: np.ndarray, wrench_map: np.ndarray, basis: SupportWrenchBasis,
                  q_u: np.ndarray, defaults: np.ndarray, joint_jacobian: np.ndarray,
                  tau_max: np.ndarray) -> CqpMpcProblem:
    """Build the full cQP-MPC (8.23)-(8.27): k N variables, every step's contact rows.

    Args:
        prediction: (8.22) at this state.
        zeta: zeta[l] (12,).
        zeta_target: zeta_d (N, 12) of the predicted steps l+1..l+N.
        q_zeta: diagonal of Q_zeta per step (12,) or (N, 12).
        wrench_map: G = Ad_sup^T (6, 6 psi), frozen.
        basis: the supports' reduced coordinates at their poses.
        q_u: diagonal of Q_u for one step (6 psi,).
        defaults: u_d = F_def (N, 6 psi) of steps l..l+N-1, world axes.
        joint_jacobian: J' (6 psi, n).
        tau_max: (n,) [N·m].
    """
    n = prediction.horizon
    k = basis.size
    b_s, e0, qz = tracking_cost(prediction, zeta, zeta_target, q_zeta)
    gt = wrench_map @ basis.transform  # (6, k)
    s = np.kron(np.eye(n), gt)
    w0 = np.tile(wrench_map @ basis.offset, n)
    b_x = b_s @ s
    e = e0 + b_s @ w0
    p, q = condensed_cost(b_x, e, qz)
    h_mat, h = regulariser(basis, q_u, defaults)
    p += np.kron(np.eye(n), h_mat)
    q += h.reshape(-1)
    scale = 1.0 / float(np.min(q_u))
    contact_a, contact_b = basis.a, basis.b
    r = contact_a.shape[0]
    t_a, t_b = torque_rows(basis, joint_jacobian, tau_max)
    a = np.zeros((n * r + t_a.shape[0], n * k))
    a_mask = np.zeros(a.shape, dtype=bool)
    for i in range(n):
        a[i * r:(i + 1) * r, i * k:(i + 1) * k] = contact_a
        a_mask[i * r:(i + 1) * r, i * k:(i + 1) * k] = contact_a != 0.0
    a[n * r:, :k] = t_a
    a_mask[n * r:, :k] = True
    b = np.concatenate([np.tile(contact_b, n), t_b])
    labels = tuple(f"contacts@{i}" for i in range(n) for _ in range(r)) + \
        tuple(f"tau_max{sign}" for sign in "+-" for _ in range(t_a.shape[0] // 2))
    return CqpMpcProblem(p * scale, q * scale, a, b, a_mask, 0, basis, "full", (b_x, e),
                         np.asarray(zeta_target, float).reshape(-1), (s, w0), scale, labels)


class CqpMpcSolver:
    """Solve a sequence of cQP-MPC problems of one shape on one Clarabel solver.

    Args:
        problem: the first problem (sets the shape, the patterns and the equilibration).
        options: Clarabel settings (default: robust, tolerance 1e-8).

    Raises:
        QpSolverError: Clarabel rejects the data, or a later problem has another shape.
    """

    def __init__(self, problem: CqpMpcProblem, options: ClarabelOptions | None = None) -> None:
        self._shape = (problem.p.shape, problem.a.shape, problem.n_eq, problem.layout)
        self._mask = problem.a_mask
        self._qp = ClarabelDenseQp(problem.p, problem.q, problem.a, problem.b,
                                   a_mask=problem.a_mask, n_eq=problem.n_eq,
                                   options=options or ClarabelOptions(tolerance=1e-8))

    def solve(self, problem: CqpMpcProblem) -> MpcSolution:
        """Update with `problem`'s values and solve; never raises on infeasibility."""
        if (problem.p.shape, problem.a.shape, problem.n_eq, problem.layout) != self._shape:
            raise QpSolverError("the cQP-MPC changed shape; build a new solver", "ShapeChanged")
        start = time.perf_counter()
        self._qp.update(problem.p, problem.q, problem.a, problem.b)
        x, status, solved, iterations = self._qp.solve()
        elapsed = time.perf_counter() - start
        return solution_of(problem, x if solved else None, status, iterations, elapsed)


def solution_of(problem: CqpMpcProblem, x: np.ndarray | None, status: str, iterations: int,
                elapsed: float) -> MpcSolution:
    """Return the :class:`MpcSolution` of `problem` at x (None: unsolved, NaN wrenches)."""
    n = problem.horizon
    psi6 = problem.basis.transform.shape[0]
    if x is None:
        nan = np.full(psi6, np.nan)
        return MpcSolution(nan, None, np.full((n, 6), np.nan), np.full((n, 12), np.nan),
                           status, solved=False, iterations=iterations, solve_time=elapsed)
    k = problem.basis.size
    first = problem.basis.transform @ x[:k] + problem.basis.offset
    s, w0 = problem.resultant_map
    b_x, e = problem.tracking_map
    return MpcSolution(first, problem.step_wrenches(x), (s @ x + w0).reshape(n, 6),
                       (b_x @ x + e + problem.zeta_target).reshape(n, 12), status,
                       solved=True, iterations=iterations, solve_time=elapsed)
