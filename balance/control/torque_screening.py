"""`TorqueScreenedSolver`: the reduced cQP with only the torque rows (6.14) that can bind.

Of the 2 n torque rows only a few are ever near their bound, but they are dense and make most
of the QP. The solver keeps `slots` joints' rows (both signs) in a QP of fixed shape, checks
every joint's torque -(B x + c) at its solution and, when one outside the slots exceeds its
limit by more than `check_tolerance`, re-solves with it added (the joints already binding stay).
A solution of the screened QP that satisfies every row is optimal for the full one (it solves a
relaxation and is feasible), so the result is the full cQP's to the solvers' tolerances. When
more joints than slots bind, or the screened solve fails without proving infeasibility, the step
falls back to a second solver with all 2 n rows (its own, robust, settings). The next step's
slots are the joints with the largest |tau_j| / tau_max,j.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from balance.control.clarabel_solver import QpSolution
from balance.control.reduced_wrench_qp import ReducedWrenchQp

__all__ = ["TorqueScreenedSolver"]

DenseQpFactory = Callable[..., object]


class TorqueScreenedSolver:
    """Solve :class:`ReducedWrenchQp` problems with screened torque rows.

    Args:
        qp: the reduced cQP workspace (refilled by the caller before each :meth:`solve`).
        factory: builds the screened QP's solver from (P, q, A, b, a_mask=..., p_mask=...,
            n_eq=...), the first n_eq rows of A being equalities (``ClarabelDenseQp`` or
            ``OsqpDenseQp`` with their settings bound).
        full_factory: the same for the fallback with all torque rows (default: `factory`).
        slots: joints whose torque rows the screened QP holds (all joints when >= n).
        check_tolerance: torque excess [N·m] above tau_max that counts as a violation.
    """

    def __init__(self, qp: ReducedWrenchQp, factory: DenseQpFactory, *,
                 full_factory: DenseQpFactory | None = None, slots: int = 4,
                 check_tolerance: float = 1e-6) -> None:
        self.qp = qp
        n = qp.torque_limits.shape[0]
        self._factories = {n: full_factory or factory}
        self.slots = max(1, min(int(slots), n))
        self._factories.setdefault(self.slots, factory)
        self.check_tolerance = float(check_tolerance)
        self._joints = np.argsort(qp.torque_limits)[:self.slots]  # weakest joints first
        # rows: the equalities (lifted form), the contact rows, then 2 k torque rows
        e, r = qp.eq_a.shape[0], qp.contact_a.shape[0]
        self._head = e + r
        self._a = {k: np.zeros((e + r + 2 * k, qp.n_vars)) for k in {self.slots, n}}
        # contact rows are constant (contact axes): their zeros are structural
        torque_mask = np.zeros((1, qp.n_vars), dtype=bool)
        torque_mask[:, :qp.nx] = True  # the lifted form's y is in no torque row
        self._mask = {k: np.vstack([qp.eq_mask, qp.contact_a != 0.0,
                                    np.repeat(torque_mask, 2 * k, axis=0)])
                      for k in self._a}
        self._b = {k: np.zeros(e + r + 2 * k) for k in {self.slots, n}}
        for k in self._a:
            self._a[k][e:e + r] = qp.contact_a
            self._b[k][:e] = qp.eq_b
            self._b[k][e:e + r] = qp.contact_b
        self._solvers: dict[int, object] = {}
        self.full_solves = 0
        self.rounds = 0

    def _fill(self, joints: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        qp, k = self.qp, joints.shape[0]
        a, b = self._a[k], self._b[k]
        e, r = qp.eq_a.shape[0], self._head
        if e:
            a[:e] = qp.eq_a
        rows = qp.torque_map[joints]
        # rows scaled to unit norm (the same constraints), so that the slots keep one scale
        # whichever joints fill them (Clarabel's equilibration, where it is on, is computed
        # once on the first problem and kept by every update)
        scale = 1.0 / np.maximum(np.sqrt(np.einsum("ij,ij->i", rows, rows)), 1e-12)
        rows *= scale[:, None]
        np.negative(rows, out=a[r:r + k])  # -(B x + c) <= tau_max
        a[r + k:] = rows  # B x + c <= tau_max
        limits, offset = qp.torque_limits[joints] * scale, qp.torque_offset[joints] * scale
        np.add(limits, offset, out=b[r:r + k])
        np.subtract(limits, offset, out=b[r + k:])
        return a, b

    def _solve_with(self, joints: np.ndarray):
        a, b = self._fill(joints)
        solver = self._solvers.get(joints.shape[0])
        if solver is None:
            solver = self._factories[joints.shape[0]](
                self.qp.p, self.qp.q, a, b, a_mask=self._mask[joints.shape[0]],
                p_mask=self.qp.p_mask, n_eq=self.qp.eq_a.shape[0])
            self._solvers[joints.shape[0]] = solver
        solver.update(None if self.qp.p_constant else self.qp.p, self.qp.q, a, b)
        return solver.solve(), solver

    def solve(self) -> QpSolution:
        """Solve the workspace's current cQP; x is the reduced solution (never raises)."""
        start = time.perf_counter()
        qp = self.qp
        n = qp.torque_limits.shape[0]
        limits = qp.torque_limits
        joints = self._joints
        kept = np.zeros(0, dtype=int)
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
            ratio = np.abs(qp.torque_map @ x + qp.torque_offset) / limits
            excess = (ratio - 1.0) * limits > self.check_tolerance
            excess[joints] = False
            if not excess.any():
                break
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
            top = np.argpartition(-ratio, self.slots - 1)[:self.slots] if self.slots < n \
                else np.arange(n)
            self._joints = top
        elapsed = time.perf_counter() - start
        return QpSolution(x if solved else np.full(qp.n_vars, np.nan), status, solved, elapsed,
                          iterations)
