"""`ActiveSetReuse`: the reduced cQP solved with the last step's active rows as equalities.

Between two 1 kHz steps the cQP's active set (the contact rows (6.13) and joint-torque rows
(6.14) that hold with equality at its optimum) rarely changes. With the last solution's active
set W written as equalities, the problem

    min 1/2 x^T P x + q^T x   s.t.  (the cQP's equalities),   a_i x = b_i   (i in W)

has no inequality left, and Clarabel solves it in its initial KKT solve (0 or 1
interior-point iteration instead of 3-6). Its solution (x, z) is the full cQP's when the
Karush-Kuhn-Tucker conditions of the full problem hold:

* primal feasibility: every contact and torque row outside W holds at x (within
  `primal_tolerance`);
* dual feasibility: the multiplier z_i of every row of W is >= 0 (within `dual_tolerance`),
  Clarabel's sign (A x + s = b, P x + q + A^T z = 0): a negative one means that the row
  would rather come off its bound;
* complementary slackness (z_i = 0 off W, a_i x = b_i on W) and stationarity hold by
  construction.

P is positive definite (Q_sup > 0), so the KKT point is the unique minimiser: the result is the
full cQP's, to the solvers' tolerances, not an approximation. When the check fails (the active
set changed: a push, a contact force reaching a friction edge, a joint leaving its limit) the
step solves the screened QP by interior point as before (:class:`TorqueScreenedSolver`), and
that solution's active set is the next step's W. Clarabel computes every solution.

The rows are evaluated at x as the unit-normalised contact rows (their slack in newtons for the
force rows) and the joint torques J'^T F (in newton-metres, as :class:`TorqueScreenedSolver`
checks them; B = J'^T T is never formed on a certified step, only its rows in W). A row is
active when within `active_tolerance` of its bound; when the active rows at x are exactly W,
every other row has at least that slack, so primal feasibility needs no further test; otherwise
the rows are checked against `primal_tolerance`. The equality QP is solved with iterative
refinement: its rows of W then hold to ~2e-11 in 0 iterations (without it, Clarabel's static
regularisation left ~5e-9 and took one iteration).

tests/balance/control/test_active_set_reuse.py holds each certified solution to the full cQP's
KKT conditions, evaluated independently in numpy; the share of certified steps and the time
per call are in bench/README.md.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from balance.control.clarabel_solver import QpSolution
from balance.control.reduced_wrench_qp import ReducedWrenchQp

__all__ = ["ActiveSetReuse"]

EqualityQpFactory = Callable[..., object]


class _EqualityQp:
    """Buffers of one working set's equality QP on the cQP's variables (n_vars,).

    Rows: the cQP's equalities (e), the working contact rows (unit-normalised, constant), then
    the working torque rows B_j x = +tau_max,j - c_j (joints at their upper bound) and
    B_j x = -tau_max,j - c_j (lower), refilled each step.
    """

    def __init__(self, qp: ReducedWrenchQp, upper: np.ndarray, lower: np.ndarray) -> None:
        nv, e, r = qp.n_vars, qp.eq_a.shape[0], qp.contact_a.shape[0]
        self.upper, self.lower = upper, lower
        contact = upper[upper < r]
        self.joints = np.concatenate([upper[upper >= r] - r, lower])
        nc, nt = contact.shape[0], self.joints.shape[0]
        #: +1 where z >= 0 certifies the row (A x <= b), -1 for the lower torque rows
        self.dual_signs = [1.0] * upper.shape[0] + [-1.0] * lower.shape[0]
        self._torque_bounds = np.array(self.dual_signs[nc:]) * qp.torque_limits[self.joints]
        self.n_fixed = e  # rows whose multiplier is free
        m = e + nc + nt
        self.a = np.zeros((m, nv))
        self.mask = np.zeros((m, nv), dtype=bool)
        self.b = np.zeros(m)
        self.a[:e], self.mask[:e], self.b[:e] = qp.eq_a, qp.eq_mask, qp.eq_b
        self.a[e:e + nc] = qp.contact_unit_a[contact]
        self.mask[e:e + nc] = self.a[e:e + nc] != 0.0  # constant: zeros are structural
        self.b[e:e + nc] = qp.contact_unit_b[contact]
        self._torque = slice(e + nc, m)
        self.mask[self._torque, :qp.nx] = True  # the lifted form's y is in no torque row
        self._e, self._nx = e, qp.nx
        self.a_varies = e + nt > 0
        self.b_varies = nt > 0 and qp.has_offset
        self.fill(qp)
        if nt and not qp.has_offset:
            self.b[self._torque] = self._torque_bounds

    def fill(self, qp: ReducedWrenchQp) -> None:
        """Write this step's equality rows and working torque rows."""
        e = self._e
        if e:
            self.a[:e] = qp.eq_a
        if self.joints.shape[0]:
            qp.torque_rows(self.joints, self.a[self._torque, :self._nx])
            if qp.has_offset:
                np.subtract(self._torque_bounds, qp.torque_offset[self.joints],
                            out=self.b[self._torque])


class ActiveSetReuse:
    """Solve :class:`ReducedWrenchQp` problems on the last active set, KKT-certified.

    Args:
        qp: the reduced cQP workspace (refilled by the caller before each :meth:`solve`).
        factory: builds an equality QP's solver from (P, q, A, b, a_mask=..., p_mask=...,
            n_eq=...) (``ClarabelDenseQp`` with its settings bound); every row is an equality.
            It must offer ``dual()``, the multipliers of the last solve.
        cost_scale: factor on P and q that the solver sees (the same minimiser; as the
            screened solver's, :func:`~balance.control.torque_screening.default_cost_scale`).
        primal_tolerance: violation [N per unit contact row, N·m] that fails the
            certificate.
        dual_tolerance: how negative a multiplier on W (scaled cost per unit row) may be.
        active_tolerance: slack [N per unit contact row, N·m] below which a row is active
            (> `primal_tolerance`).
        releases: re-solves per step after releasing the rows of W with negative
            multipliers.
        cache_size: working sets whose solvers are kept (least recently used dropped).

    Attributes:
        attempts: steps that tried a working set; certified: those whose solution was
            certified (the others fell back to the interior-point solve); iterations: the
            interior-point iterations of the certified solves, summed; refused_dual,
            refused_primal: the refusals by a negative multiplier, by a violated row.
    """

    def __init__(self, qp: ReducedWrenchQp, factory: EqualityQpFactory, *,
                 cost_scale: float = 1.0, primal_tolerance: float = 1e-6,
                 dual_tolerance: float = 1e-6, active_tolerance: float = 1e-5,
                 releases: int = 1, cache_size: int = 16) -> None:
        if not active_tolerance > primal_tolerance:
            raise ValueError("active_tolerance must exceed primal_tolerance")
        self.qp = qp
        self._factory = factory
        self.cost_scale = float(cost_scale)
        self.primal_tolerance = float(primal_tolerance)
        self.dual_tolerance = float(dual_tolerance)
        self.active_tolerance = float(active_tolerance)
        self.releases = max(0, int(releases))
        self.cache_size = max(1, int(cache_size))
        r, n = qp.contact_a.shape[0], qp.torque_limits.shape[0]
        self._r = r
        self._lower_active = self.active_tolerance - qp.torque_limits
        self._lower_violation = -qp.torque_limits - self.primal_tolerance
        self._read_bounds()
        self._p = np.zeros((qp.n_vars, qp.n_vars))
        self._q = np.zeros(qp.n_vars)
        self._p_version = qp.p_version
        if qp.p_constant:
            np.multiply(qp.p, self.cost_scale, out=self._p)
        self._values = np.zeros(r + n)
        self._wrenches = np.zeros(qp.transform.shape[0])
        self._contact_values, self._torques = self._values[:r], self._values[r:]  # views
        # the active set's masks, one buffer: rows at their upper bound (r + n), then joints
        # at their lower bound (n); its bytes are the working set's key
        self._masks = np.zeros(r + 2 * n, dtype=bool)
        self._upper_mask, self._lower_mask = self._masks[:r + n], self._masks[r + n:]
        self._key: bytes | None = None
        self._problems: dict[bytes, tuple[_EqualityQp, object]] = {}
        self._p_seen: dict[bytes, int] = {}  # the P version each cached solver holds
        self.attempts = 0
        self.certified = 0
        self.iterations = 0
        self.refused_dual = 0
        self.refused_primal = 0

    def _read_bounds(self) -> None:
        """Take the rows' upper bounds from the workspace (its contact b can be relaxed)."""
        qp = self.qp
        upper = np.concatenate([qp.contact_unit_b, qp.torque_limits])
        self._upper_active = upper - self.active_tolerance
        self._upper_violation = upper + self.primal_tolerance
        self._b_version = qp.b_version

    @property
    def torque(self) -> np.ndarray:
        """B x + c (n,) [N·m] at the last evaluated solution (tau = -(B x + c))."""
        return self._torques

    @property
    def working_set(self) -> tuple[np.ndarray, np.ndarray] | None:
        """The working set W, or None before the first solution.

        (rows at their upper bound: contact rows 0..r-1, then joints j as r + j; joints at
        -tau_max).
        """
        if self._key is None:
            return None
        masks = np.frombuffer(self._key, dtype=bool)
        split = self._upper_mask.shape[0]
        return masks[:split].nonzero()[0], masks[split:].nonzero()[0]

    def _evaluate(self, x: np.ndarray) -> bytes:
        """Evaluate the rows at x (n_vars,) into ``_values``; return the key of its active set.

        ``_values`` = (unit contact rows x (r,), J'^T F (n,)), F = T x + F0 (``_wrenches``).
        """
        qp = self.qp
        np.matmul(qp.contact_unit_a, x, out=self._contact_values)
        self._wrenches = qp.wrenches(x)
        qp.joint_torques(self._wrenches, self._torques)
        np.greater(self._values, self._upper_active, out=self._upper_mask)
        np.less(self._torques, self._lower_active, out=self._lower_mask)
        return self._masks.tobytes()

    def observe(self, x: np.ndarray) -> None:
        """Take the active rows at solution `x` (n_vars,) as the next step's working set."""
        self._key = self._evaluate(x)

    def set_working_set(self, upper: np.ndarray, lower: np.ndarray) -> None:
        """Set the working set W (as :attr:`working_set` gives it).

        `upper`: rows at their upper bound (contact rows 0..r-1, then the joints at +tau_max as
        r + j); `lower`: the joints at -tau_max.
        """
        masks = np.zeros(self._masks.shape[0], dtype=bool)
        masks[np.asarray(upper, dtype=np.intp)] = True
        masks[self._upper_mask.shape[0] + np.asarray(lower, dtype=np.intp)] = True
        self._key = masks.tobytes()

    def _problem(self) -> tuple[_EqualityQp, object, bool]:
        """Return the working set's equality QP, its solver and whether it needs P again.

        A new solver is built with this step's data; a cached one needs P when the weights
        changed since it last saw it.
        """
        key = self._key
        entry = self._problems.pop(key, None)
        stale_p = entry is not None and self._p_seen.get(key) != self._p_version
        self._p_seen[key] = self._p_version
        if entry is None:
            eq = _EqualityQp(self.qp, *self.working_set)
            solver = self._factory(self._p, self._q, eq.a, eq.b, a_mask=eq.mask,
                                   p_mask=self.qp.p_mask, n_eq=eq.a.shape[0])
            entry = (eq, solver)
            if len(self._problems) >= self.cache_size:
                self._p_seen.pop(dropped := next(iter(self._problems)), None)
                self._problems.pop(dropped)
        else:
            entry[0].fill(self.qp)
        self._problems[key] = entry  # most recently used last
        return (*entry, stale_p)

    def solve(self) -> QpSolution | None:
        """Return the workspace's cQP solution on the working set if certified, else None.

        x (n_vars,) is the reduced solution, as :meth:`TorqueScreenedSolver.solve`'s. When
        rows of W come out with negative multipliers (rows that the last solution touched
        without binding) they are released and the equality QP solved once more (at most
        `releases` times per step). On success the working set becomes this solution's
        active set; on failure it is kept (the caller solves otherwise and calls
        :meth:`observe`).
        """
        if self._key is None:
            return None
        start = time.perf_counter()
        self.attempts += 1
        qp = self.qp
        if qp.b_version != self._b_version:  # a contact switch: the cached rows are stale
            self._read_bounds()
            self._problems.clear()
            self._p_seen.clear()
        if qp.p_version != self._p_version or not qp.p_constant:  # new weights, or P moves
            np.multiply(qp.p, self.cost_scale, out=self._p)
            self._p_version = qp.p_version
        np.multiply(qp.q, self.cost_scale, out=self._q)
        releases = self.releases
        while True:
            eq, solver, stale_p = self._problem()
            solver.update(None if qp.p_constant and not stale_p else self._p, self._q,
                          eq.a if eq.a_varies else None, eq.b if eq.b_varies else None)
            x, status, solved, iterations = solver.solve()
            if not solved:
                return None
            if not eq.dual_signs:
                break
            # sign-corrected multipliers of W's rows (Python floats: a few entries)
            z = [s * v for s, v in zip(eq.dual_signs, solver.dual()[eq.n_fixed:], strict=True)]
            if min(z) >= -self.dual_tolerance:
                break
            if not releases:
                self.refused_dual += 1
                return None  # a working row would come off its bound
            releases -= 1
            keep = np.array(z) >= -self.dual_tolerance
            n_upper = eq.upper.shape[0]
            self.set_working_set(eq.upper[keep[:n_upper]], eq.lower[keep[n_upper:]])
        key = self._evaluate(x)
        if key != self._key:  # rows outside W became active: check every row
            if (self._values > self._upper_violation).any() or \
                    (self._torques < self._lower_violation).any():
                self.refused_primal += 1
                return None  # a row outside W is violated
            self._key = key
        self.certified += 1
        self.iterations += iterations
        return QpSolution(x, status, solved, time.perf_counter() - start, iterations,
                          self._wrenches)
