r"""The support LP of the static support polygon in span form, and its parametric walk.

Every contact wrench is a combination of its generators (``contact.span_matrix()``, moved to
world axes about the clipping-box centre p): F_i = sum_k lambda_ik v_ik + sum_l mu_il r_il with
lambda, mu >= 0 and sum_k lambda_ik = 1 (the convexity row of a contact with fmax). A cone
(fmin = 0, no fmax) has no such row; with fmin > 0 and no fmax the vertices are fmin r_il, so the
contact enters as its rays alone and one row sum_l mu_il - surplus = fmin (every generator has
f_z = 1, so the sum is f_z >= fmin): the same set with half the columns and less degeneracy.
Balance W lambda = w0 + B c (eq. 3.26 with the required wrench of
:meth:`~feasibility.stance.stance.Stance.required_contact_wrench_affine`) splits, with M the
(tau_x, tau_y) rows of B (invertible: gravity has a z component), into

- c = M^-1 (W_xy lambda - w0_xy): the CoM is a linear function T lambda + c0 of the generators;
- four equalities (rows f and tau_z of W, minus B M^-1 times rows tau_x, tau_y) = rhs.

Ray variables are measured in units of the weight m|g_z| (so every row is O(1) and the costs T
are lever arms in metres); with the square clipping box as four rows with slacks the LP has
8 + (fmin and convexity rows) rows and is solved by the dense tableau simplex of
:mod:`~feasibility.support_polygon.dense_simplex` (phase 1 prices a big-M composite of the
phase-1 cost and d = +x, then phase 2 finishes the optimum for d = +x).

Only the objective d . c depends on the direction d = (cos t, sin t), so the reduced costs of a
basis are r(t) = cos t r_x + sin t r_y, linear in d: a basis optimal at t stays optimal up to the
first angle where some r_j turns negative, t + s_j with s_j = atan2(r_j(t), -r_j'(t)) in [0, pi].
:meth:`SpanLp.walk` is a parametric simplex around the polygon: from the optimum at t = 0 it
pivots the column whose reduced cost turns negative first, one pivot per polygon vertex when
nothing is degenerate (a degenerate vertex or an edge through several LP vertices takes a few
pivots at one angle, Bland's rule after a run of them), until the optimality ranges cover
[0, 2 pi]. Consecutive bases share the support line at their common angle, so the outer polygon
of Bretl-Lall (the support half-planes) coincides with the inner one (the hull of the points):
the polygon is exact to the simplex's round-off. Columns whose (r_x, r_y) are below about
_ZERO_COST (basic ones, or ones that do not move the CoM) never enter; a column may enter up to
_ZERO_COST / |r_j| rad late, which leaves the points LP vertices.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import cast

import numpy as np

from feasibility.exceptions import NumericalError
from feasibility.stance.stance import Stance
from feasibility.support_polygon.dense_simplex import (
    BLAND_AFTER,
    iterate,
    leaving_row,
    pivot,
)

__all__ = ["SpanLp", "SupportShot"]

_ZERO_COST = 1e-11
"""A column with |(r_x, r_y)| <= this [m per unit variable] does not move the CoM: never enters."""

_BIG_M = 1e2
"""Weight of the phase-1 cost against d = +x while driving the artificials out (then phase 2)."""

_LIFT = 1e-14
"""Added to every reduced cost r_j(t) [m per unit variable] before atan2: a round-off -0 is +."""

_NO_TURN = 1e-9
"""A basis optimal over less than this [rad] is a pivot in place: its point lies within
_NO_TURN times the edge length of the segment joining its neighbours, and is not recorded."""

_TWO_PI = 2.0 * math.pi

Tableau = tuple[np.ndarray, np.ndarray]
"""A simplex state: (basis, tableau)."""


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
        state: a feasible tableau, optimal for d = +x (opaque), or None if no CoM balances.
        pivots: total pivots so far (phases 1 and 2 included).
    """

    def __init__(self, stance: Stance, *, centre: np.ndarray, box: float) -> None:
        self.pivots = 0
        self._offset = (float(centre[0]), float(centre[1]))
        built = _build(stance, self._offset, float(box))
        if built is None:
            self.state = None  # a row 0 = b != 0: nothing balances
            return
        t, basis, c0 = built
        self._offset = (self._offset[0] + c0[0], self._offset[1] + c0[1])
        self._feas = 1e-9 * max(1.0, float(t[:-4, -1].max()))
        self.state = self._phase_one(t, basis)

    # -- public ---------------------------------------------------------------------------------

    def support(self, angle: float, state: object = None) -> SupportShot:
        """Maximise (cos angle, sin angle) . c_xy from a feasible tableau (a warm start).

        `state` is a shot's state or None for :attr:`state`; the shot's [lo, hi] is the exact
        range of directions for which its basis stays optimal.
        """
        basis, t = cast(Tableau, state) if state is not None else self._balanced()  # ours
        m = basis.shape[0]
        basis = basis.copy()
        t = np.vstack([t, math.cos(angle) * t[m] + math.sin(angle) * t[m + 1]])  # + d's costs
        costs = t[m:m + 2, :-1]
        pivots = iterate(t, basis, m + 2, self._feas)
        t = t[:-1]
        self.pivots += pivots
        ahead, back = _turning_angles(angle, costs)
        return SupportShot(point=self._point(t, m), lo=angle - back, hi=angle + ahead,
                           state=(basis, t), pivots=pivots)

    def walk(self) -> np.ndarray:
        """Return the polygon's support points, ccw, by the parametric simplex (module docstring).

        Returns:
            One point [m] (world x-y) per basis whose optimality range has positive length
            (consecutive repeats left out), in the order of their directions from t = 0 to
            2 pi, shape (k, 2), k >= 1.

        Raises:
            NumericalError: if a ratio test finds no row (unbounded despite the box) or the walk
                does not close within its pivot limit.
        """
        basis, state = self._balanced()
        basis = basis.copy()
        m, n = basis.shape[0], state.shape[1] - 1
        full = np.empty((m + 3, n + 1))  # the tableau and a row of ones, never pivoted
        full[:m + 2] = state
        full[m + 2] = 1.0
        t, costs = full[:m + 2], full[m:, :-1]
        rot, pair = np.empty((2, 3)), np.empty((2, n))
        rot[0, 2], rot[1, 2] = _LIFT, -_ZERO_COST
        value, slope = pair  # r(t) + _LIFT and -r'(t) - _ZERO_COST of every column
        steps = np.empty(n)
        points = [(math.inf, math.inf)]
        angle, stalled, pivots, limit = 0.0, 0, 0, 50 * (m + n)
        while True:
            rot[0, 0] = c = math.cos(angle)
            rot[0, 1] = rot[1, 0] = math.sin(angle)
            rot[1, 1] = -c
            # s_j = atan2(r_j, -r_j'); the offsets send columns with r_j = r_j' = 0 (basic, or
            # not moving the CoM) to about pi; a column entering late by <= 1e-11 / |r_j| rad
            # still gives an optimal basis (the points stay LP vertices)
            np.dot(rot, costs, out=pair)
            np.arctan2(value, slope, out=steps)
            j = int(steps.argmin())
            if stalled >= BLAND_AFTER:  # Bland: lowest index among the first to turn
                j = int(np.flatnonzero(steps <= steps[j] + 1e-12)[0])
            step = float(steps[j])
            if step > _NO_TURN:  # a basis optimal over a range: its point is a vertex
                x, y = float(t[m, -1]), float(t[m + 1, -1])
                last = points[-1]
                if abs(x - last[0]) + abs(y - last[1]) > 1e-12:
                    points.append((x, y))
                stalled = 0
            else:  # a pivot at this angle: along an edge, degenerate, or (step < 0) a column
                stalled += 1  # turned negative by round-off: a primal pivot repairs it
                step = max(step, 0.0)
            if angle + step >= _TWO_PI:
                break
            angle += step
            r, entry, _ = leaving_row(t, basis, j, bland=stalled >= BLAND_AFTER)
            if r < 0:
                raise NumericalError("support LP unbounded despite the clipping box")
            pivot(t, basis, r, j, entry)
            pivots += 1
            if pivots > limit:
                raise NumericalError(f"support polygon walk did not close in {limit} pivots")
        self.pivots += pivots
        if len(points) > 2 and sum(map(abs, np.subtract(points[-1], points[1]))) <= 1e-12:
            points.pop()  # back at the start
        return np.array(points[1:]) + self._offset

    # -- internals ------------------------------------------------------------------------------

    def _point(self, t: np.ndarray, m: int) -> np.ndarray:
        """The CoM [m] of a tableau: the cost rows' right-hand sides are T x (see _build)."""
        return np.array([t[m, -1] + self._offset[0], t[m + 1, -1] + self._offset[1]])

    def _balanced(self) -> Tableau:
        """The feasible tableau; NumericalError when nothing balances (state None)."""
        if self.state is None:
            raise NumericalError("no CoM balances this stance: there is no support polygon")
        return self.state

    def _phase_one(self, t: np.ndarray, basis: np.ndarray) -> Tableau | None:
        """(basis, tableau) feasible for A x = b, x >= 0 and optimal for d = +x, or None.

        Rows without a slack start with an (unstored) artificial. The last two tableau rows are
        the phase-1 cost and the composite (cost of d = +x) + _BIG_M (phase-1 cost): the
        composite is priced first, so that phase 1 ends close to the optimum for +x; if
        artificials are left (_BIG_M too small) the phase-1 cost alone finishes. Both rows, and
        rows left redundant, are dropped before phase 2.
        """
        m, n = basis.shape[0], t.shape[1] - 1
        self.pivots += iterate(t, basis, m + 3, self._feas)  # the composite row first
        if -float(t[m + 2, -1]) > self._feas * m:  # _BIG_M too small, or infeasible
            self.pivots += iterate(t, basis, m + 2, self._feas)
            if -float(t[m + 2, -1]) > self._feas * m:
                return None
        rows = np.ones(m, dtype=bool)
        for r in np.flatnonzero(basis >= n):  # a zero artificial left basic
            entries = np.abs(t[r, :-1])
            entries[basis[basis < n]] = 0.0
            j = int(entries.argmax())
            if entries[j] > 1e-9:  # pivot it out (degenerate)
                pivot(t, basis, int(r), j)
                self.pivots += 1
            else:  # the row is a combination of the others: drop it
                rows[r] = False
        t = t[np.r_[rows, True, True, False, False]] if not rows.all() else t[:-2]
        basis = basis[rows]
        m = basis.shape[0]
        self.pivots += iterate(t, basis, m, self._feas)
        return basis, t


def _generators(stance: Stance, centre: tuple[float, float], inv_weight: float,
                w0: np.ndarray) -> tuple[np.ndarray, list[tuple[int, int, float]]]:
    """[W | w0] about p = (centre, 0), world axes, per unit weight, shape (6, n + 1), convexity.

    Vertex columns are wrenches times `inv_weight` (1 / (m|g_z|)), ray and line columns are
    unchanged (their variables count in units of the weight); ``convexity`` lists, for each
    contact that is not a cone, (start, stop, fmin): its vertex columns with fmin = 0 (a
    convexity row, sum = 1) or, with fmin > 0 and no fmax, its ray columns and fmin per unit
    weight (a normal-force row, sum >= fmin). `w0` (6,) is the last column.
    Each generator g (a row, contact frame) maps to g Ad^-T(R, x - p)^T (wrench_to_world_matrix
    moved to p), all contacts in one batched product.
    """
    px, py = centre
    local: list[np.ndarray] = []
    maps: list[tuple[tuple[float, ...], ...]] = []
    counts: list[int] = []
    convexity: list[tuple[int, int, float]] = []
    n = 0
    for contact in stance.contacts:
        span = contact.span_matrix()
        pose = contact.transform_contact_to_world
        x, y, z = pose.translation.tolist()
        x, y = x - px, y - py
        (a, b, c), (d, e, f), (g, h, i) = pose.rotation.tolist()
        to_world = (  # rows: the images of the local (f, tau) unit vectors: R e_k, x x R e_k
            (a, d, g, y * g - z * d, z * a - x * g, x * d - y * a),
            (b, e, h, y * h - z * e, z * b - x * h, x * e - y * b),
            (c, f, i, y * i - z * f, z * c - x * i, x * f - y * c),
            (0.0, 0.0, 0.0, a, d, g),
            (0.0, 0.0, 0.0, b, e, h),
            (0.0, 0.0, 0.0, c, f, i),
        )
        k = n
        vertices, fmin = span.vertices, contact.fmin
        if contact.fmax is None:  # a cone (fmin = 0), or vertices fmin g_k and rays g_k
            if fmin > 0:  # f_z = sum of the ray variables >= fmin (generators have f_z = 1)
                convexity.append((n, n + span.rays.shape[0], fmin * inv_weight))
        else:  # the polytope conv(vertices): a convexity row
            convexity.append((n, n + vertices.shape[0], 0.0))
            local.append(vertices * inv_weight)
            n += vertices.shape[0]
        if span.rays.shape[0]:
            local.append(span.rays)
            n += span.rays.shape[0]
        if span.lines.shape[0]:
            local += [span.lines, -span.lines]
            n += 2 * span.lines.shape[0]
        maps.append(to_world)
        counts.append(n - k)
    local.append(w0[None, :])
    maps.append(_IDENTITY6)
    counts.append(1)
    per_row = np.array(maps).repeat(counts, axis=0)  # (n + 1, 6, 6)
    return np.matmul(np.concatenate(local)[:, None, :], per_row)[:, 0, :].T, convexity


_IDENTITY6 = tuple(tuple(float(i == j) for j in range(6)) for i in range(6))


def _build(stance: Stance, centre: tuple[float, float],
           box: float) -> tuple[np.ndarray, np.ndarray, tuple[float, float]] | None:
    """The phase-1 tableau, its starting basis and c0 [m] (c - centre = T x + c0), or None.

    Columns: the generators of :func:`_generators`, the four box slacks, the right-hand side;
    rows: the four balance equalities, the box rows sign (T x + c0)_axis + slack = box, the
    fmin and convexity rows, then the cost rows -T (x, y), the phase-1 cost and the composite
    (cost of d = +x) + _BIG_M (phase-1 cost). Rows are scaled to unit max-norm and flipped to
    b >= 0. None if a zero row has b != 0 (nothing balances).
    """
    px, py = centre
    w0, b_mat = stance.required_contact_wrench_affine()
    b = b_mat.tolist()
    inv_weight = 1.0 / abs(b[3][1])  # 1 / (m |g_z|): the unit of the variables
    # the required wrench per unit weight with the CoM at p, then its moments about p
    f0, f1, f2, t0, t1, t2 = ((w + row[0] * px + row[1] * py) * inv_weight
                              for w, row in zip(w0.tolist(), b, strict=True))
    w0p = np.array((f0, f1, f2, t0 - py * f2, t1 + px * f2, t2 - px * f1 + py * f0))
    wrench, convexity = _generators(stance, centre, inv_weight, w0p)
    n = wrench.shape[1] - 1
    (b00, b01), (b10, b11) = b[3], b[4]
    det = (b00 * b11 - b01 * b10) * inv_weight
    m00, m01, m10, m11 = b11 / det, -b01 / det, -b10 / det, b00 / det  # M^-1 per unit weight
    rows: list[Sequence[float]] = []  # each tableau row as a combination of those of [W | w0]
    for index in (0, 1, 2, 5):  # equalities: W_k - B_k M^-1 W_xy = w0_k - B_k M^-1 w0_xy
        b0, b1 = b[index][0] * inv_weight, b[index][1] * inv_weight
        row = [0.0, 0.0, 0.0, -(b0 * m00 + b1 * m10), -(b0 * m01 + b1 * m11), 0.0]
        row[index] = 1.0
        rows.append(row)
    rows += [(0, 0, 0, m00, m01, 0), (0, 0, 0, -m00, -m01, 0),  # box: +-(c - centre) <= box
             (0, 0, 0, m10, m11, 0), (0, 0, 0, -m10, -m11, 0),
             (0, 0, 0, -m00, -m01, 0), (0, 0, 0, -m10, -m11, 0)]  # costs -T (x, y)
    combined = np.array(rows) @ wrench  # (10, n + 1); box rhs: T x + c0 = box -> -c0 = M^-1 w0
    m = 8 + len(convexity)
    surplus = [r for r, (_, _, fmin) in enumerate(convexity, start=8) if fmin > 0]
    t = np.zeros((m + 4, n + 5 + len(surplus)))
    t[:8, :n] = combined[:8, :n]
    t[:8, -1] = combined[:8, -1]
    t[4:8, -1] += box
    t[4:8, n:n + 4] = _EYE4
    for r, (lo, hi, fmin) in enumerate(convexity, start=8):
        t[r, lo:hi] = 1.0
        t[r, -1] = fmin if fmin > 0 else 1.0
    for k, r in enumerate(surplus):  # sum of the normal forces - surplus = fmin
        t[r, n + 4 + k] = -1.0
    t[m:m + 2, :n] = combined[8:, :n]
    c0 = (float(combined[8, -1]), float(combined[9, -1]))  # the cost rows on w0: -M^-1 w0_xy
    scale = np.abs(t[:m, :-1]).max(axis=1)
    if scale[:4].min() == 0.0:  # an equality row 0 = b (box and convexity rows are never 0)
        zero = np.flatnonzero(scale == 0.0)
        rhs = np.abs(t[:m, -1])
        if np.any(rhs[zero] > 1e-9 * max(1.0, float(rhs.max()))):
            return None
        t, scale, m = np.delete(t, zero, axis=0), np.delete(scale, zero), m - zero.size
    signed = np.copysign(scale, t[:m, -1])  # scale and flip to b >= 0
    t[:m] /= signed[:, None]
    first_box = m - len(convexity) - 4
    artificial = [-1.0] * m  # the phase-1 cost: minus the rows that start with an artificial
    stored = t.shape[1] - 1
    basis = list(range(stored, stored + m))  # artificials (not stored), but unflipped slacks
    for k, negative in enumerate((signed[first_box:first_box + 4] < 0).tolist()):
        if not negative:
            basis[first_box + k] = n + k
            artificial[first_box + k] = 0.0
    np.matmul(artificial, t[:m], out=t[-2])
    np.add(t[m], _BIG_M * t[-2], out=t[-1])  # the composite row: cost of d = +x + _BIG_M phase 1
    return t, np.array(basis), c0


_EYE4 = np.eye(4)


def _turning_angles(angle: float, costs: np.ndarray) -> tuple[float, float]:
    """How far [rad] the direction can turn ccw and cw from `angle` with the basis optimal."""
    c, s = math.cos(angle), math.sin(angle)
    value, slope = np.array([[c, s], [s, -c]]) @ costs
    value = np.maximum(value, 0.0)
    moving = np.hypot(value, slope) > _ZERO_COST
    if not moving.any():
        return math.pi, math.pi
    ahead = float(np.arctan2(value[moving], slope[moving]).min())
    back = float(np.arctan2(value[moving], -slope[moving]).min())
    return ahead, back
