"""`TorqueScreenedSolver`: the reduced cQP with only the torque rows (6.14) that can bind.

Of the 2 n torque rows only a few are ever near their bound, but they are dense and make most
of the QP. The solver holds the rows (both signs) of the joints that were near their limit at
the last solution (|tau_j| >= `hold_ratio` tau_max,j, at most `slots` of them, the largest
first), checks every joint's torque -(B x + c) at its solution and, when one it does not hold
exceeds its limit by more than `check_tolerance`, re-solves with it added (the joints already
binding stay). A solution of the screened QP that satisfies every row is optimal for the full
one (it solves a relaxation and is feasible), so the result is the full cQP's to the solvers'
tolerances. When more joints than slots bind, or the screened solve fails without proving
infeasibility, the step falls back to a second solver with all 2 n rows (its own, robust,
settings). Each number k of held joints has its own solver of fixed shape, built on first use;
with no joint near its limit (the G1 standing: every |tau_j| < 0.3 tau_max,j) the QP has no
torque row at all (timings: bench/README.md).

With `reuse` (the controller's default on Clarabel) each step first tries the last
solution's active set as equalities (:class:`ActiveSetReuse`); the screened interior-point
solve runs only when that is not certified, and sets the next step's active set.

Each held joint's two rows are written with one slack s_j = B_j x / |B_j| (an equality row)
and two bounds on s_j alone: the same constraints, with one dense row per joint instead of two
(the KKT systems factor with less fill; timings: bench/README.md).
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from balance.control.active_set_reuse import ActiveSetReuse
from balance.control.clarabel_solver import QpSolution
from balance.control.reduced_wrench_qp import ReducedWrenchQp

__all__ = ["TorqueScreenedSolver", "default_cost_scale"]

DenseQpFactory = Callable[..., object]


def default_cost_scale(qp: ReducedWrenchQp) -> float:
    """Return 1 / (the smallest positive weight of Q_c, Q_sup, Q_int) of `qp`: Clarabel's cost.

    With the default weights (Q_c = 10, Q_int = 1, Q_sup = 1e-3) the support-default term
    (6.12), which alone fixes the distribution inside the null space of the CoM map, is ~1e-3
    of the cost; at scale 1 it sits near Clarabel's absolute gap tolerance. Scaled by 1e3 the
    minimiser is the same, Clarabel resolves that term and needs fewer interior-point
    iterations (the errors and iteration counts on the G1 are in bench/README.md).
    """
    weights = np.concatenate([qp.q_com, qp.weights])
    positive = weights[weights > 0.0]
    return float(1.0 / positive.min()) if positive.size else 1.0


class _ScreenedQp:
    """Buffers of the screened QP with k torque slots, on (x (n_vars,), s (k,)).

    Rows: the cQP's equalities (e), the slack rows B_j x / |B_j| - s_j = 0 (k), the contact
    rows (r), then -s_j <= (tau_max,j + c_j) / |B_j| (k) and s_j <= (tau_max,j - c_j) / |B_j|
    (k). The first e + k rows are equalities. The cost is the cQP's times `cost_scale`.
    """

    def __init__(self, qp: ReducedWrenchQp, k: int, cost_scale: float) -> None:
        nv, e, r = qp.n_vars, qp.eq_a.shape[0], qp.contact_a.shape[0]
        self.k, self.n_eq, self.n = k, e + k, nv + k
        self.cost_scale = cost_scale
        self.p = np.zeros((self.n, self.n))
        np.multiply(qp.p, cost_scale, out=self.p[:nv, :nv])
        self.p_mask = np.zeros((self.n, self.n), dtype=bool)
        self.p_mask[:nv, :nv] = qp.p_mask
        self.q = np.zeros(self.n)
        self.a = np.zeros((e + 2 * k + r + k, self.n))
        self.mask = np.zeros(self.a.shape, dtype=bool)
        self.b = np.zeros(self.a.shape[0])
        self.a[:e, :nv], self.mask[:e, :nv] = qp.eq_a, qp.eq_mask
        slack = np.eye(k)
        self.a[e:e + k, nv:] = -slack
        self.mask[e:e + k, :qp.nx] = True  # the lifted form's y is in no torque row
        self.mask[e:e + k, nv:] = slack != 0.0
        self._contact = slice(e + k, e + k + r)
        self.a[self._contact, :nv] = qp.contact_a
        self.mask[self._contact, :nv] = qp.contact_a != 0.0  # constant: zeros are structural
        self.b[self._contact] = qp.contact_b
        self.a[e + k + r:e + 2 * k + r, nv:] = -slack
        self.a[e + 2 * k + r:, nv:] = slack
        self.mask[e + k + r:, nv:] = np.vstack([slack, slack]) != 0.0
        self._slack_rows = slice(e, e + k)
        self._lower = slice(e + k + r, e + 2 * k + r)
        self._upper = slice(e + 2 * k + r, None)
        self._e, self._nv = e, nv
        #: which of A and b change between steps (the equality and slack rows, the bounds)
        self.a_varies = e + k > 0
        self.b_varies = k > 0
        #: the workspace's P and b versions last copied (a contact switch bumps them)
        self.p_version, self.b_version = qp.p_version, qp.b_version
        self.p_fresh = self.b_fresh = False

    def fill(self, qp: ReducedWrenchQp, joints: np.ndarray) -> None:
        """Write this step's P, q, equalities and the torque rows of `joints`."""
        nv, e = self._nv, self._e
        self.p_fresh = qp.p_version != self.p_version
        if not qp.p_constant or self.p_fresh:
            np.multiply(qp.p, self.cost_scale, out=self.p[:nv, :nv])
            self.p_version = qp.p_version
        self.b_fresh = qp.b_version != self.b_version
        if self.b_fresh:  # a support relaxed or restored (6.111)
            self.b[self._contact] = qp.contact_b
            self.b_version = qp.b_version
        np.multiply(qp.q, self.cost_scale, out=self.q[:nv])
        if e:
            self.a[:e, :nv] = qp.eq_a
        if not self.k:
            return
        rows = qp.torque_map[joints]
        # rows scaled to unit norm (the same constraints), so that the slots keep one scale
        # whichever joints fill them (Clarabel's equilibration, where it is on, is computed
        # once on the first problem and kept by every update)
        scale = np.add.reduce(np.square(rows), axis=1)  # |B_j|^2 (ufuncs: no Python wrapper)
        np.maximum(scale, 1e-24, out=scale)
        np.power(scale, -0.5, out=scale)
        np.multiply(rows, scale[:, None], out=self.a[self._slack_rows, :nv])
        lower, upper = self.b[self._lower], self.b[self._upper]
        np.multiply(qp.torque_limits[joints], scale, out=lower)
        if qp.has_offset:
            offset = qp.torque_offset[joints] * scale
            np.subtract(lower, offset, out=upper)  # B x + c <= tau_max
            lower += offset  # -(B x + c) <= tau_max
        else:
            upper[:] = lower


class TorqueScreenedSolver:
    """Solve :class:`ReducedWrenchQp` problems with screened torque rows.

    Args:
        qp: the reduced cQP workspace (refilled by the caller before each :meth:`solve`).
        factory: builds the screened QP's solver from (P, q, A, b, a_mask=..., p_mask=...,
            n_eq=...), the first n_eq rows of A being equalities (``ClarabelDenseQp`` or
            ``OsqpDenseQp`` with their settings bound).
        full_factory: the same for the fallback with all torque rows (default: `factory`).
        slots: the most joints whose torque rows the screened QP holds (all joints when >= n).
        hold_ratio: a joint is held at the next step when |tau_j| >= hold_ratio tau_max,j at
            this one (0: always `slots` joints, the largest |tau_j| / tau_max,j).
        check_tolerance: torque excess [N·m] above tau_max that counts as a violation.
        cost_scale: factor on P and q that the solvers see (the same minimiser). The
            controller gives Clarabel :func:`default_cost_scale` (the reasons are there);
            OSQP keeps 1 (its ADMM step size is tuned to the unscaled cost: scaled by 1e3 its
            QP took 13 times as long on the hand-on-wall stance, bench_controller_step.py).
        reuse: tried first at each step: the last solution's active set as equalities,
            accepted when KKT certifies it (:class:`ActiveSetReuse`); every solved step
            sets its working set. None: every step solves the screened QP.
    """

    def __init__(self, qp: ReducedWrenchQp, factory: DenseQpFactory, *,
                 full_factory: DenseQpFactory | None = None, slots: int = 4,
                 hold_ratio: float = 0.8, check_tolerance: float = 1e-6,
                 cost_scale: float = 1.0, reuse: ActiveSetReuse | None = None) -> None:
        self.qp = qp
        self.reuse = reuse
        self.cost_scale = float(cost_scale)
        n = qp.torque_limits.shape[0]
        self._full_factory = full_factory or factory
        self.slots = max(1, min(int(slots), n))
        self._factory = factory
        self.hold_ratio = float(hold_ratio)
        self.check_tolerance = float(check_tolerance)
        self._none = np.zeros(0, dtype=int)
        self._joints = self._none  # none held before the first solution
        self._qps: dict[int, _ScreenedQp] = {}
        self._violation = qp.torque_limits + self.check_tolerance
        self._inverse_limits = 1.0 / qp.torque_limits
        self._solvers: dict[int, object] = {}
        self.full_solves = 0
        self.rounds = 0
        self._held_stale = False

    def _solve_with(self, joints: np.ndarray):
        k = joints.shape[0]
        screened = self._qps.get(k)
        if screened is None:
            screened = self._qps[k] = _ScreenedQp(self.qp, k, self.cost_scale)
        screened.fill(self.qp, joints)
        solver = self._solvers.get(k)
        if solver is None:
            n = self.qp.torque_limits.shape[0]
            factory = self._full_factory if k == n else self._factory
            solver = factory(screened.p, screened.q, screened.a, screened.b,
                             a_mask=screened.mask, p_mask=screened.p_mask, n_eq=screened.n_eq)
            self._solvers[k] = solver
        solver.update(None if self.qp.p_constant and not screened.p_fresh else screened.p,
                      screened.q, screened.a if screened.a_varies else None,
                      screened.b if screened.b_varies or screened.b_fresh else None)
        x, status, solved, its = solver.solve()
        return (x[:self.qp.n_vars] if solved else x, status, solved, its), solver

    def _hold(self, ratio: np.ndarray) -> None:
        """Hold, at the next step, the joints with |tau_j| / tau_max,j = `ratio` near 1."""
        n = ratio.shape[0]
        if self.slots >= n:
            self._joints = np.arange(n)
            return
        near = (ratio >= self.hold_ratio).nonzero()[0]  # the largest first
        if near.shape[0] > self.slots:
            near = near[np.argpartition(-ratio[near], self.slots - 1)[:self.slots]]
        self._joints = near

    def solve(self) -> QpSolution:
        """Solve the workspace's current cQP (never raises).

        x is the reduced solution; ``wrenches`` its F = T x + F0 (world axes) when solved.
        """
        start = time.perf_counter()
        if self.reuse is not None:
            certified = self.reuse.solve()
            if certified is not None:
                self._held_stale = True  # held joints: from its torques, when next needed
                return certified
            if self._held_stale:
                self._hold(np.abs(self.reuse.torque) * self._inverse_limits)
                self._held_stale = False
        qp = self.qp
        n = qp.torque_limits.shape[0]
        limits = qp.torque_limits
        joints = self._joints
        kept = self._none
        iterations = 0
        while True:
            self.rounds += 1
            (x, status, solved, its), solver = self._solve_with(joints)
            iterations += its
            full = joints.shape[0] == n
            if not solved:
                if full or solver.is_infeasible(status):  # a relaxation's infeasibility holds
                    break
                joints = np.arange(n)
                self.full_solves += 1
                continue
            # |tau_j| = |B x + c| = |J'^T F|: from the wrenches, without forming B
            wrenches = qp.wrenches(x)
            tau = np.empty(n)
            qp.joint_torques(wrenches, tau)
            np.abs(tau, out=tau)
            excess = tau > self._violation
            excess[joints] = False
            if not excess.any():
                break
            ratio = tau / limits
            kept = np.union1d(kept, np.union1d(np.flatnonzero(excess),
                                               joints[ratio[joints] >= 1.0 - 1e-6]))
            if kept.shape[0] > self.slots:
                joints = np.arange(n)
                self.full_solves += 1
                continue
            order = np.argsort(-ratio)
            rest = order[~np.isin(order, kept)]
            joints = np.concatenate([kept, rest[:self.slots - kept.shape[0]]])
        if solved:
            np.multiply(tau, self._inverse_limits, out=tau)
            self._hold(tau)
            if self.reuse is not None:
                self.reuse.observe(x)
        elapsed = time.perf_counter() - start
        return QpSolution(x if solved else np.full(qp.n_vars, np.nan), status, solved, elapsed,
                          iterations, wrenches if solved else None)
