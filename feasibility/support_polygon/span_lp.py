"""The support LP of ray shooting in span form, with a small warm-started dense simplex.

Ray shooting maximises d . c_xy over the CoM positions that balance. In span form every contact
wrench is a combination of its generators (``contact.span_matrix()``, moved to the world
origin): F_i = sum_k lambda_ik v_ik + sum_l mu_il r_il with lambda, mu >= 0 and
sum_k lambda_ik = 1 (no vertex row when the only vertex is the origin, i.e. a cone). Balance
w = W lambda = w0 + B c (eq. 3.26 with the required wrench of
:meth:`~feasibility.stance.stance.Stance.required_contact_wrench_affine`) splits, with
B = U S V^T (rank 2), into

- four equalities N^T W lambda = N^T w0 (N spans the null space of B^T: forces and tau_z), and
- c = B^+ (W lambda - w0): the CoM is a linear function of lambda.

With the square clipping box as four rows with slacks, the LP has about 4 + n_contacts + 4 rows:
a dense revised simplex solves it in microseconds. Between shots only the objective changes, so
the previous optimal basis stays feasible (a warm start); the basis also gives, exactly, the
range of directions [lo, hi] for which the found point stays optimal (reduced costs linear in
d), which ray shooting uses to confirm edges without extra LPs.

Pricing is Dantzig's (most negative reduced cost), switching to Bland's rule after a run of
degenerate pivots so that cycling cannot occur.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from feasibility.exceptions import NumericalError
from feasibility.stance.stance import Stance
from feasibility.wrench import wrench_to_world_matrix

__all__ = ["SpanLp", "SupportShot"]

_PIVOT = 1e-11  # smallest |pivot| (rows scaled to unit max-norm)
_OPTIMAL = 1e-10  # reduced costs above -_OPTIMAL count as optimal (costs have unit scale)
_BLAND_AFTER = 20  # degenerate pivots in a row before Bland's rule takes over


@dataclass(frozen=True)
class SupportShot:
    """One solved support LP.

    Attributes:
        point: argmax of d . c_xy [m], world x-y, shape (2,).
        lo: smallest direction angle [rad] for which `point` stays optimal (<= the shot's).
        hi: largest such angle [rad] (>= the shot's); [lo, hi] is within the point's normal cone.
        state: the optimal simplex tableau (opaque), to warm-start neighbouring shots.
        pivots: simplex pivots this shot took.
    """

    point: np.ndarray
    lo: float
    hi: float
    state: object = field(repr=False, compare=False)
    pivots: int = 0


class SpanLp:
    """max d . c_xy over the lifted polytope in span form, built once per stance.

    Args:
        stance: contacts (span forms), mass, gravity and loads.
        centre: clipping box centre [m], world x-y, shape (2,).
        box: clipping box half-width [m].

    Attributes:
        state: the feasible tableau after phase 1 (opaque), or None if no CoM balances (EMPTY).
        pivots: total pivots so far (phase 1 included).
    """

    def __init__(self, stance: Stance, *, centre: np.ndarray, box: float) -> None:
        w0, b_mat = stance.required_contact_wrench_affine()
        columns, convexity = [], []
        for contact in stance.contacts:
            span = contact.span_matrix()
            to_world = wrench_to_world_matrix(contact.transform_contact_to_world)
            vertices, rays = span.vertices @ to_world.T, span.rays @ to_world.T
            lines = span.lines @ to_world.T
            if not (vertices.shape[0] == 1 and not vertices.any()):  # not a cone: convexity row
                convexity.append((len(columns), len(columns) + vertices.shape[0]))
                columns.extend(vertices)
            columns.extend(rays)
            columns.extend(lines)
            columns.extend(-lines)
        wrench = np.array(columns).T  # (6, n): generators about the world origin
        u, _, _ = np.linalg.svd(b_mat)
        null = u[:, 2:]  # (6, 4): orthogonal to B's columns
        pinv = np.linalg.pinv(b_mat)
        n = wrench.shape[1]
        self._t = np.hstack([pinv @ wrench, np.zeros((2, 4))])  # c = T x + c0
        self._c0 = -pinv @ w0
        a = np.zeros((4 + len(convexity) + 4, n + 4))
        b = np.zeros(a.shape[0])
        a[:4, :n], b[:4] = null.T @ wrench, null.T @ w0
        for r, (lo, hi) in enumerate(convexity, start=4):
            a[r, lo:hi], b[r] = 1.0, 1.0
        for k, (axis, sign) in enumerate(((0, 1.0), (0, -1.0), (1, 1.0), (1, -1.0))):
            r = a.shape[0] - 4 + k  # sign (T x + c0)_axis + slack = sign centre_axis + box
            a[r], a[r, n + k] = sign * self._t[axis], 1.0
            b[r] = box + sign * (centre[axis] - self._c0[axis])
        scale = np.max(np.abs(a), axis=1)
        keep = scale > 0
        self.pivots = 0
        if np.any(~keep & (np.abs(b) > 1e-9 * max(1.0, float(np.max(np.abs(b)))))):
            self.state = None  # a row 0 = b != 0: nothing balances
            return
        a, b = a[keep] / scale[keep, None], b[keep] / scale[keep]
        flip = b < 0
        a[flip], b[flip] = -a[flip], -b[flip]
        self._a, self._b = a, b
        self._costs = -self._t  # minimise -(d . c): cost rows for d = e_x and d = e_y
        self._feas = 1e-9 * max(1.0, float(np.max(b)))
        slack = {a.shape[0] - 4 + k: n + k for k in range(4) if not flip[a.shape[0] - 4 + k]}
        self.state = self._phase_one(slack)

    # -- public ---------------------------------------------------------------------------------

    def support(self, angle: float, state: object) -> SupportShot:
        """Maximise (cos angle, sin angle) . c_xy from a feasible tableau (a warm start)."""
        basis, body, rhs = (np.array(part, copy=True) for part in state)
        m = basis.shape[0]
        weights = np.array([math.cos(angle), math.sin(angle)])
        pivots = _iterate(basis, body, rhs, lambda: weights @ body[m:m + 2], self._feas)
        self.pivots += pivots
        lo, hi = _optimal_range(angle, body[m], body[m + 1])
        point = self._t[:, basis] @ rhs[:m] + self._c0
        return SupportShot(point=point, lo=lo, hi=hi, state=(basis, body, rhs), pivots=pivots)

    # -- phase 1 --------------------------------------------------------------------------------

    def _phase_one(self, slack: dict[int, int]) -> tuple | None:
        """A feasible tableau of {A x = b, x >= 0} (artificials driven out), or None.

        Box rows start with their slack basic (unless flipped); the other rows get artificials.
        The tableau holds B^-1 A, then the reduced costs of d = e_x and d = e_y.
        """
        m, n = self._a.shape
        art_rows = [r for r in range(m) if r not in slack]
        k = len(art_rows)
        a1 = np.hstack([self._a, np.eye(m)[:, art_rows]])
        basis = np.array([slack.get(r, n + art_rows.index(r) if r in art_rows else 0)
                          for r in range(m)])
        costs = np.vstack([np.hstack([self._costs, np.zeros((2, k))]),
                           np.r_[np.zeros(n), np.ones(k)]])
        body, rhs = _tableau(a1, self._b, costs, basis)
        self.pivots += _iterate(basis, body, rhs, lambda: body[m + 2], self._feas)
        if float(np.sum(rhs[:m][basis >= n])) > self._feas * m:
            return None
        rows = np.ones(m, dtype=bool)
        for r in range(m):
            if basis[r] < n:
                continue
            entries = np.abs(body[r, :n])
            entries[basis[basis < n]] = 0.0
            j = int(entries.argmax())
            if entries[j] > 1e-9:  # pivot the (zero) artificial out
                _pivot(basis, body, rhs, r, j)
            else:  # the row is a combination of the others: drop it
                rows[r] = False
        keep = np.r_[rows, True, True, False]  # drop the phase-1 cost row
        return basis[rows], body[keep][:, :n].copy(), rhs[keep].copy()


def _tableau(a: np.ndarray, b: np.ndarray, costs: np.ndarray,
             basis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """[B^-1 A; costs - c_B B^-1 A] and [B^-1 b; -c_B B^-1 b] for a basis."""
    binv = np.linalg.inv(a[:, basis])
    body = binv @ a
    rhs = binv @ b
    return (np.vstack([body, costs - costs[:, basis] @ body]),
            np.concatenate([rhs, -costs[:, basis] @ rhs]))


def _pivot(basis: np.ndarray, body: np.ndarray, rhs: np.ndarray, r: int, j: int) -> None:
    """Make column j basic in row r: one rank-1 update of the whole tableau (in place)."""
    column = body[:, j].copy()
    pivot_row = body[r] / column[r]
    pivot_rhs = rhs[r] / column[r]
    body -= column[:, None] * pivot_row
    rhs -= column * pivot_rhs
    body[r], rhs[r] = pivot_row, pivot_rhs
    basis[r] = j


def _iterate(basis: np.ndarray, body: np.ndarray, rhs: np.ndarray, reduced_costs,
             feas: float) -> int:
    """Primal simplex on a feasible tableau until `reduced_costs()` >= 0; returns the pivots."""
    m = basis.shape[0]
    degenerate = 0
    limit = 50 * (m + body.shape[1])
    for pivots in range(limit):
        reduced = reduced_costs()
        if degenerate < _BLAND_AFTER:
            j = int(reduced.argmin())
            if reduced[j] >= -_OPTIMAL:
                return pivots
        else:
            improving = np.nonzero(reduced < -_OPTIMAL)[0]
            if improving.size == 0:
                return pivots
            j = int(improving[0])
        column = body[:m, j]
        rows = np.nonzero(column > _PIVOT)[0]
        if rows.size == 0:
            raise NumericalError("support LP unbounded despite the clipping box")
        ratios = np.maximum(rhs[rows], 0.0) / column[rows]
        best = float(ratios.min())
        ties = rows[ratios <= best + 1e-12]
        leave = int(ties[basis[ties].argmin()])  # Bland's tie-break: lowest index leaves
        degenerate = degenerate + 1 if best <= feas else 0
        _pivot(basis, body, rhs, leave, j)
    raise NumericalError(f"support LP simplex did not converge in {limit} pivots")


def _optimal_range(angle: float, r_x: np.ndarray, r_y: np.ndarray) -> tuple[float, float]:
    """Angles [lo, hi] around `angle` where cos t r_x + sin t r_y >= 0 for every column."""
    active = np.hypot(r_x, r_y) > 1e-12
    if not active.any():
        return angle - math.pi, angle + math.pi
    delta = (np.arctan2(r_y[active], r_x[active]) - angle + math.pi) % (2 * math.pi) - math.pi
    hi = angle + float(delta.min()) + math.pi / 2
    lo = angle + float(delta.max()) - math.pi / 2
    return min(lo, angle), max(hi, angle)
