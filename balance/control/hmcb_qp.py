"""`HmcbWrenchQp`: the HMCB wrench distribution (7.16)-(7.21) on the MCB's cQP core.

Variables F_task = (F_sup; F_2; ...; F_r). With U_t, L_t the upper (6) and lower (n) rows of
task t's Xi columns (7.15) and F_t = F_t^ctrl + delta_t:

    min 1/2 delta_sup^T Q_sup delta_sup + 1/2 sum_t delta_t^T Q_t delta_t        (7.17)-(7.19)
    G F_sup - sum_t U_t delta_t = w,  w = m g0 + sum_t U_t F_t^ctrl             (7.16)
    A_i F_i <= b_i (each support's rows in its surface axes)                    (7.20)
    |tau| <= tau_max,  tau = -J'_sup^T F_sup + sum_t L_t (F_t^ctrl + delta_t)   (7.21)-(7.22)

(G = Ad_sup^T; the support's Xi block is J_sup^T acting on -F_sup, whose rows are G and J'^T.)

``reduced`` (default): for a given e = G F_sup - w the delta of least cost is
delta_t = Q_t^-1 U_t^T S^-1 e, S = sum_t U_t Q_t^-1 U_t^T (6 x 6), of cost 1/2 e^T S^-1 e. So
without (7.21) the problem is the MCB's reduced cQP on F_sup alone with Q_c = S^-1 (written as
G' = L_S^-1 G, w' = L_S^-1 w, Q_c = I, :class:`ReducedWrenchQp`). When its solution keeps every
torque strictly within tau_max it is the optimum of the whole problem (a relaxation's optimum
that is feasible); otherwise the step is solved as written (``reference``: z and every delta_t
as variables, the 6 equalities and 2 n torque rows), on the same :class:`ClarabelDenseQp`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from scipy.linalg import lapack

from balance.control.active_set_reuse import ActiveSetReuse
from balance.control.clarabel_solver import ClarabelDenseQp, ClarabelOptions
from balance.control.mcb_controller import FAST_CLARABEL, SupportTask
from balance.control.reduced_wrench_qp import ReducedWrenchQp
from balance.control.torque_screening import TorqueScreenedSolver, default_cost_scale
from balance.exceptions import QpSolverError

__all__ = ["HmcbSolution", "HmcbWrenchQp"]

#: S's regularisation, relative to its trace (keeps L_S defined when the tasks' upper rows
#: span fewer than 6 directions: those directions of (7.16) then hold to ~1e-12)
S_REGULARISATION = 1e-12


def _cholesky(s: np.ndarray) -> np.ndarray:
    """Return L (lower), L L^T = S + eps tr(S) I (`S_REGULARISATION`)."""
    s = s.copy()
    s[np.diag_indices(s.shape[0])] += S_REGULARISATION * max(float(np.trace(s)), 1e-300)
    chol, info = lapack.dpotrf(s, lower=True, clean=True)
    if info != 0:
        raise QpSolverError("the tasks' weight matrix S is not positive definite",
                            "BadWeights")
    return chol


@dataclass(frozen=True)
class _Step:
    """One step's data shared by the solves (see :meth:`HmcbWrenchQp.solve`)."""

    g: np.ndarray
    j_sup: np.ndarray
    upper: np.ndarray
    lower: np.ndarray
    w: np.ndarray
    tau_ctrl: np.ndarray
    support_default: np.ndarray | None


@dataclass(slots=True)
class HmcbSolution:
    """One step's distribution.

    Attributes:
        wrenches: F_sup (6 psi_sup,) [N, N·m], world axes about each support frame.
        residuals: (delta_2; ...; delta_r) (sum m_t,), the tasks' order.
        torques: tau = Xi_l F_opt (n,) [N·m] (7.22), before any clamp.
        status: Clarabel's status name; solved: Solved or AlmostSolved.
        iterations: interior-point iterations; formulation: "reduced" or "reference".
    """

    wrenches: np.ndarray
    residuals: np.ndarray
    torques: np.ndarray
    status: str
    solved: bool
    iterations: int
    formulation: str


class HmcbWrenchQp:
    """The cQP of one HMCB controller (fixed supports and task sizes).

    Args:
        supports: the support tasks (their rows, surface axes).
        q_sup: Q_sup's diagonal (6 psi_sup,); task_weights: Q_t's diagonal (sum m_t,).
        torque_limits: tau_max (n,) [N·m] of (7.21).
        tolerance: Clarabel's tolerance.
        formulation: "reduced" (the reference form only when a torque limit binds) or
            "reference" (every step as written).
    """

    def __init__(self, supports: Sequence[SupportTask], *, q_sup: np.ndarray,
                 task_weights: np.ndarray, torque_limits: np.ndarray, tolerance: float,
                 formulation: Literal["reduced", "reference"] = "reduced") -> None:
        self.formulation = formulation
        self.q_sup = np.asarray(q_sup, float)
        self.weights = np.asarray(task_weights, float)
        self._inv_weights = 1.0 / self.weights
        self.torque_limits = np.asarray(torque_limits, float)
        # no torque row binds in the relaxation (its limits are out of reach): the torques
        # (7.22) are checked after each solve, with the deltas
        self.reduced = ReducedWrenchQp([s.reduction() for s in supports], 0, q_com=np.ones(6),
                                       q_sup=self.q_sup, q_int=np.zeros(0),
                                       torque_limits=np.full(self.torque_limits.shape, 1e12),
                                       lifted=False)
        self.cost_scale = float(1.0 / self.q_sup.min())
        self._tolerance = tolerance
        self._fast: TorqueScreenedSolver | None = None
        self._full: ClarabelDenseQp | None = None
        self._empty = np.zeros(0)
        self._held: tuple[int, ...] = ()
        self._held_solvers: dict[tuple[int, ...], ClarabelDenseQp] = {}
        self.slots = 6
        self.hold_ratio = 0.8
        self.max_rounds = 4

    def solve(self, *, wrench_map: np.ndarray, joint_jacobian: np.ndarray,
              rotations: np.ndarray, upper: np.ndarray, lower: np.ndarray,
              controls: np.ndarray, gravity_wrench: np.ndarray,
              support_default: np.ndarray | None, bias: np.ndarray | None = None
              ) -> HmcbSolution:
        """Solve one step.

        Args:
            wrench_map: G = Ad_sup^T (6, 6 psi_sup).
            joint_jacobian: J'_sup (6 psi_sup, n).
            rotations: R_S (psi_sup, 3, 3), each support's surface axes.
            upper: U (6, sum m_t), the upper rows of the tasks' Xi columns (7.15).
            lower: L (n, sum m_t), their lower rows.
            controls: F^ctrl (sum m_t,).
            gravity_wrench: m g0 (6,).
            support_default: F_sup^def (6 psi_sup,) or None (zero).
            bias: tau_mu (nv,) (7.14): its upper part joins (7.16), its lower part (7.22).
        """
        w = gravity_wrench + upper @ controls
        tau_ctrl = lower @ controls
        if bias is not None:
            w += bias[:6]
            tau_ctrl += bias[6:]
        s = (upper * self._inv_weights) @ upper.T
        chol = _cholesky(s)
        g_scaled, _ = lapack.dtrtrs(chol, wrench_map, lower=True)
        w_scaled, _ = lapack.dtrtrs(chol, w, lower=True)
        rq = self.reduced
        rq.update(wrench_map=np.asarray(g_scaled), joint_jacobian=joint_jacobian,
                  support_rotations=rotations, com_wrench=np.asarray(w_scaled),
                  interaction_wrench=self._empty, support_default=support_default)
        if self.formulation == "reduced":
            step = _Step(wrench_map, joint_jacobian, upper, lower, w, tau_ctrl, support_default)
            held = self._held
            iterations = 0
            for _ in range(self.max_rounds):
                solution = (self._solve_free(step, chol) if not held
                            else self._solve_held(step, held))
                if solution is None:
                    break
                iterations += solution.iterations
                ratio = np.abs(solution.torques) / self.torque_limits
                worst = float(ratio.max())
                over = ([int(j) for j in np.flatnonzero(ratio > 1.0 + 1e-7) if j not in held]
                        if worst > 1.0 + 1e-7 else [])
                if not over:
                    solution.iterations = iterations
                    if worst < self.hold_ratio:
                        self._held = ()
                    else:
                        order = np.argsort(-ratio)[:self.slots]
                        self._held = tuple(sorted(int(j) for j in order
                                                  if ratio[j] >= self.hold_ratio))
                    return solution
                held = tuple(sorted({*held, *over}))
        return self._solve_reference(wrench_map, joint_jacobian, upper, lower, w, tau_ctrl,
                                     support_default)

    def _solve_free(self, step: _Step, chol: np.ndarray) -> HmcbSolution | None:
        """The problem without (7.21) on F_sup alone (Q_c = S^-1); None when unsolved."""
        if self._fast is None:
            self._fast = self._relaxation_solver()
        solution = self._fast.solve()
        if not solution.solved or solution.wrenches is None:
            return None
        wrenches = solution.wrenches
        status, solved, iterations = solution.status, True, solution.iterations
        y, _ = lapack.dpotrs(chol, step.g @ wrenches - step.w, lower=True)
        residuals = self._inv_weights * (step.upper.T @ y)
        torques = step.tau_ctrl + step.lower @ residuals - step.j_sup.T @ wrenches
        return HmcbSolution(wrenches, residuals, torques, status, solved, iterations, "reduced")

    def _relaxation_solver(self) -> TorqueScreenedSolver:
        """The MCB's reduced-cQP solver on the relaxation (no torque row can bind in it).

        Fast Clarabel settings, each step first on the last active set (KKT-certified,
        :class:`ActiveSetReuse`), a robust full-row fallback, as the MCB's.
        """
        fast = dataclasses.replace(FAST_CLARABEL, tolerance=self._tolerance)
        robust = ClarabelOptions(tolerance=self._tolerance)
        exact = dataclasses.replace(fast, iterative_refinement=True)

        def screened(p, q, a, b, **pattern):
            return ClarabelDenseQp(p, q, a, b, options=fast, **pattern)

        def full(p, q, a, b, **pattern):
            return ClarabelDenseQp(p, q, a, b, options=robust, **pattern)

        def equality(p, q, a, b, **pattern):
            return ClarabelDenseQp(p, q, a, b, options=exact, **pattern)

        scale = default_cost_scale(self.reduced)
        reuse = ActiveSetReuse(self.reduced, equality, cost_scale=scale)
        return TorqueScreenedSolver(self.reduced, screened, full_factory=full,
                                    cost_scale=scale, reuse=reuse)

    def _solve_held(self, step: _Step, held: tuple[int, ...]) -> HmcbSolution | None:
        """The problem with the torque rows of joints `held`, on (z, s), s = L_held delta.

        For given e = G F_sup - w and s the least-cost delta is Q^-1 B^T S_h^-1 (e; s) with
        B = [U; L_held], S_h = B Q^-1 B^T: the cost 1/2 (e; s)^T S_h^-1 (e; s); the held
        joints' torques -J'_j^T F_sup + tau_j^ctrl + s_j are bounded by +- tau_max,j.
        """
        rq, scale, k = self.reduced, self.cost_scale, len(held)
        rows = list(held)
        t, f0, nx = rq.transform, rq.offset, rq.nx
        b_mat = np.vstack([step.upper, step.lower[rows]])
        chol = _cholesky((b_mat * self._inv_weights) @ b_mat.T)
        lifted = np.zeros((6 + k, nx + k))
        lifted[:6, :nx] = step.g @ t
        lifted[6:, nx:] = np.eye(k)
        offset = np.zeros(6 + k)
        offset[:6] = step.g @ f0 - step.w
        h, _ = lapack.dtrtrs(chol, lifted, lower=True)
        r0, _ = lapack.dtrtrs(chol, offset, lower=True)
        p = h.T @ h
        p[:nx, :nx] += t.T @ (self.q_sup[:, None] * t)
        ref = f0 if step.support_default is None else f0 - step.support_default
        q = h.T @ r0
        q[:nx] += t.T @ (self.q_sup * ref)
        j_rows = step.j_sup.T[rows] @ t  # (k, nx)
        free = step.tau_ctrl[rows] - step.j_sup.T[rows] @ f0
        tau_rows = np.hstack([-j_rows, np.eye(k)])
        r = rq.contact_unit_a.shape[0]
        a = np.vstack([np.hstack([rq.contact_unit_a, np.zeros((r, k))]), tau_rows, -tau_rows])
        limit = self.torque_limits[rows]
        b = np.concatenate([rq.contact_unit_b, limit - free, limit + free])
        solver = self._held_solvers.get(held)
        if solver is None:
            fast = dataclasses.replace(FAST_CLARABEL, tolerance=self._tolerance)
            mask = a != 0.0  # the contact rows' block pattern (constant); torque rows dense
            mask[r:] = True
            solver = self._held_solvers[held] = ClarabelDenseQp(p * scale, q * scale, a, b,
                                                                options=fast, a_mask=mask)
        solver.update(p * scale, q * scale, a, b)
        x, status, solved, iterations = solver.solve()
        if x is None:
            return None
        wrenches = rq.wrenches(x[:nx])
        e = np.concatenate([step.g @ wrenches - step.w, x[nx:]])
        y, _ = lapack.dpotrs(chol, e, lower=True)
        residuals = self._inv_weights * (b_mat.T @ y)
        torques = step.tau_ctrl + step.lower @ residuals - step.j_sup.T @ wrenches
        return HmcbSolution(wrenches, residuals, torques, status, solved, iterations, "reduced")

    def _solve_reference(self, g, j_sup, upper, lower, w, tau_ctrl, support_default
                         ) -> HmcbSolution:
        """(7.16)-(7.21) as written, on (z, delta) with the 6 equalities and 2 n torque rows."""
        rq = self.reduced
        t, f0 = rq.transform, rq.offset
        nx, nd = rq.nx, self.weights.shape[0]
        ref = -f0 if support_default is None else support_default - f0
        p = np.zeros((nx + nd, nx + nd))
        p[:nx, :nx] = t.T @ (self.q_sup[:, None] * t)
        p[nx:, nx:] = np.diag(self.weights)
        q = np.concatenate([-(t.T @ (self.q_sup * ref)), np.zeros(nd)])
        torque_rows = np.hstack([-(j_sup.T @ t), lower])
        torque_free = tau_ctrl - j_sup.T @ f0
        tau_max = self.torque_limits
        r = rq.contact_unit_a.shape[0]
        a = np.vstack([np.hstack([g @ t, -upper]),
                       np.hstack([rq.contact_unit_a, np.zeros((r, nd))]),
                       torque_rows, -torque_rows])
        b = np.concatenate([w - g @ f0, rq.contact_unit_b, tau_max - torque_free,
                            tau_max + torque_free])
        scale = self.cost_scale
        if self._full is None:
            self._full = ClarabelDenseQp(p * scale, q * scale, a, b, n_eq=6,
                                         options=ClarabelOptions(tolerance=self._tolerance))
        self._full.update(p * scale, q * scale, a, b)
        x, status, solved, iterations = self._full.solve()
        if x is None:
            nan = np.full(6 * rq.n_support, np.nan)
            return HmcbSolution(nan, np.full(nd, np.nan), np.full(tau_max.shape, np.nan),
                                status, solved, iterations, "reference")
        wrenches = rq.wrenches(x[:nx])
        residuals = x[nx:]
        torques = torque_free + torque_rows @ x
        return HmcbSolution(wrenches, residuals, torques, status, solved, iterations,
                            "reference")
