r"""The support region with extra linear rows on the contact wrenches: e.g. joint torque limits.

Given rows R F <= r on the stacked contact wrenches F = (F_1; ...; F_n) (F_i = (f_i, tau_i)
about contact i's position, world axes: the variables of
:func:`~feasibility.stance.wrench_distribution.build_contact_constraints`), the region is the
projection onto the CoM's (x, y) of the lifted polytope

.. math:: \{(F, c_{xy}) : A_i F_i \le b_i,\ R F \le r,\ G F = w_0 + B c_{xy}\}

(the static polygon's, thesis 3.52-3.56, with the extra rows). For joint torque limits
(:mod:`balance.regions.torque_rows`) the rows are -tau_max <= g(q) - J(q)^T F <= tau_max at a
fixed posture: linear in F and independent of c, so the region is exact for that model and
contained in the static polygon (which has the same rows but R).

The projection is computed by Bretl-Lall ray shooting (:func:`shoot_polygon`, the static
polygon's refinement, to ``margin_band``) on one face-form LP held warm by HiGHS
(:class:`~feasibility.regions.warm_lp.WarmLp`). The LP along an edge's outward normal gives
the rows whose duals are non-zero there: the joints that bind on that edge (the refinement
shoots along every edge's normal; an edge it did not is solved once more).
:func:`constrained_margin` is the per-CoM LP oracle (cold HiGHS solves through
:func:`feasibility.lp.solve_lp`), the independent reference the tests use.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError, NumericalError
from feasibility.lp import LpStatus, solve_lp
from feasibility.regions.warm_lp import WarmLp
from feasibility.stance.stance import Stance
from feasibility.stance.wrench_distribution import ContactConstraints, build_contact_constraints
from feasibility.support_polygon.ray_shooting import (
    CLIP_BOX_HALF_WIDTH,
    clip_box_centre,
    finish_polygon,
    shoot_polygon,
)
from feasibility.support_polygon.span_lp import SupportShot
from feasibility.support_polygon.support_polygon import PolygonKind, SupportPolygon
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["BINDING_DUAL", "ConstrainedRegion", "WrenchRows", "constrained_margin",
           "constrained_region"]

BINDING_DUAL = 1e-9
"""Smallest |dual| [m per unit of the scaled row] for which a row counts as binding an edge."""


@dataclass(frozen=True)
class WrenchRows:
    """Extra rows ``A @ F <= b`` on the stacked contact wrenches F (6n,) (module docstring).

    Attributes:
        A: shape (k, 6n), contacts in stance order.
        b: shape (k,).
        labels: one per row, e.g. ``"left_knee_joint<=tau_max"``.
        groups: one per row, the name that binding is reported by (e.g. the joint's).
    """

    A: np.ndarray
    b: np.ndarray
    labels: tuple[str, ...]
    groups: tuple[str, ...]

    def __post_init__(self) -> None:
        a, b = np.asarray(self.A, float), np.asarray(self.b, float).ravel()
        if a.ndim != 2 or a.shape[0] != b.shape[0] or not (len(self.labels) == len(self.groups)
                                                           == b.shape[0]):
            raise InvalidInputError(f"WrenchRows: A {a.shape}, b {b.shape}, {len(self.labels)} "
                                    f"labels and {len(self.groups)} groups do not match")
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            raise InvalidInputError("WrenchRows: A and b must be finite")
        object.__setattr__(self, "A", a)
        object.__setattr__(self, "b", b)


@dataclass(frozen=True)
class ConstrainedRegion:
    """The region and what bounds each of its edges.

    Attributes:
        polygon: CoM (x, y) [m], world frame, ccw; method ``"torque_limited"`` (or the name
            given).
        binding: per edge (vertex i to i + 1), the sorted groups of the extra rows binding it;
            an empty tuple is an edge of the static polygon (only contact rows bind).
        lps: number of LPs solved (shots and edge LPs).
    """

    polygon: SupportPolygon
    binding: tuple[tuple[str, ...], ...]
    lps: int


def _scaled(stance: Stance, rows: WrenchRows, tolerances: Tolerances
            ) -> tuple[ContactConstraints, np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None:
    """Contact and extra rows on F, each scaled to unit norm on (f, tau / L); and the rest."""
    cons = build_contact_constraints(stance)
    n6 = 6 * cons.n_contacts
    if rows.A.shape[1] != n6:
        raise InvalidInputError(f"WrenchRows has {rows.A.shape[1]} columns, the stance's "
                                f"wrenches {n6}")
    scale = np.tile(np.r_[np.ones(3), np.full(3, tolerances.length_scale)], cons.n_contacts)
    a = np.vstack([cons.A_ub, rows.A])
    b = np.concatenate([cons.b_ub, rows.b])
    norms = np.linalg.norm(a * scale, axis=1)
    flat = norms < 1e-15
    extra = np.r_[np.zeros(cons.A_ub.shape[0], bool), np.ones(rows.A.shape[0], bool)]
    if np.any(flat & (b < 0)):
        return None  # a row 0 <= b < 0: e.g. gravity alone exceeds a joint's limit
    norms[flat] = 1.0
    return cons, a / norms[:, None], b / norms, extra, flat


def _lifted_lp(stance: Stance, cons: ContactConstraints, a_ub: np.ndarray, b_ub: np.ndarray,
               centre: np.ndarray, clip_box: float) -> WarmLp:
    """The face-form LP on (F, c_xy): rows, then equalities, then G F - B c = w0; c in the box."""
    n6 = a_ub.shape[1]
    w0, b_mat = stance.required_contact_wrench_affine()
    k_eq = cons.A_eq.shape[0]
    a = np.zeros((a_ub.shape[0] + k_eq + 6, n6 + 2))
    a[:a_ub.shape[0], :n6] = a_ub
    a[a_ub.shape[0]:a_ub.shape[0] + k_eq, :n6] = cons.A_eq
    a[a_ub.shape[0] + k_eq:, :n6] = cons.contact_map
    a[a_ub.shape[0] + k_eq:, n6:] = -b_mat
    lo = np.concatenate([np.full(a_ub.shape[0], -np.inf), cons.b_eq, w0])
    hi = np.concatenate([b_ub, cons.b_eq, w0])
    col_lo = np.r_[np.full(n6, -np.inf), centre - clip_box]
    col_hi = np.r_[np.full(n6, np.inf), centre + clip_box]
    return WarmLp(a, lo, hi, col_lo, col_hi)


def constrained_region(
    stance: Stance,
    rows: WrenchRows,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
    clip_box: float = CLIP_BOX_HALF_WIDTH,
    method: str = "torque_limited",
) -> ConstrainedRegion:
    """Return the CoM region with the contact rows and `rows` (module docstring).

    Args:
        stance: contacts, mass, gravity, loads.
        rows: the extra rows on the stacked contact wrenches.
        tolerances: ``margin_band`` [m] is the shooting accuracy and the merge tolerance.
        clip_box: half-width [m] of the box around the contacts that cuts an unbounded region.
        method: the name recorded on the polygon.

    Returns:
        A :class:`ConstrainedRegion` (world x-y [m]).

    Raises:
        NumericalError: if the shots do not converge; SolverError: if HiGHS fails.
    """
    start = time.perf_counter()
    centre = clip_box_centre(stance)
    scaled = _scaled(stance, rows, tolerances)
    if scaled is None:
        return ConstrainedRegion(SupportPolygon(PolygonKind.EMPTY, np.zeros((0, 2)),
                                                method=method,
                                                seconds=time.perf_counter() - start), (), 0)
    cons, a_ub, b_ub, extra, flat = scaled
    keep = ~flat
    a_ub, b_ub, extra = a_ub[keep], b_ub[keep], extra[keep]
    n6 = a_ub.shape[1]
    lp = _lifted_lp(stance, cons, a_ub, b_ub, centre, clip_box)
    cost = np.zeros(n6 + 2)

    def solve(direction: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        cost[n6:] = -direction
        return lp.solve(cost)

    if solve(np.zeros(2)) is None:
        polygon = SupportPolygon(PolygonKind.EMPTY, np.zeros((0, 2)), method=method,
                                 seconds=time.perf_counter() - start, extras={"lps": 1})
        return ConstrainedRegion(polygon, (), lp.solves)

    labels = np.array(rows.groups + ("",), dtype=object)
    owner = np.full(a_ub.shape[0], len(rows.groups))
    owner[extra] = np.flatnonzero(keep[len(keep) - rows.A.shape[0]:])
    shots: list[tuple[np.ndarray, tuple[str, ...]]] = []  # (direction, binding groups)

    def bound(direction: np.ndarray, duals: np.ndarray) -> tuple[str, ...]:
        hits = owner[(np.abs(duals[:a_ub.shape[0]]) > BINDING_DUAL) & extra]
        groups = tuple(sorted({str(labels[j]) for j in hits}))
        shots.append((direction, groups))
        return groups

    def support(angle: float, _hint: object) -> SupportShot:
        direction = np.array([math.cos(angle), math.sin(angle)])
        found = solve(direction)
        if found is None:
            raise NumericalError("a support LP of a feasible region came back infeasible")
        bound(direction, found[1])
        return SupportShot(point=found[0][n6:].copy(), lo=angle, hi=angle, state=None)

    points, _ = shoot_polygon(support, tol=tolerances.margin_band)
    extras: dict[str, Any] = {}
    polygon = finish_polygon(points, tol=tolerances.margin_band, centre=centre, box=clip_box,
                             method=method, start=start, extras=extras)
    binding = []
    v = polygon.vertices
    if v.shape[0] >= 3:
        for i in range(v.shape[0]):
            edge = v[(i + 1) % v.shape[0]] - v[i]
            normal = np.array([edge[1], -edge[0]]) / np.hypot(edge[0], edge[1])
            # the shot along this edge's normal already has its duals (the refinement shoots
            # along every edge's normal); else one more LP
            done = next((groups for d, groups in shots if d @ normal > 1.0 - 1e-12), None)
            if done is None:
                found = solve(normal)
                done = bound(normal, found[1]) if found is not None else ()
            binding.append(done)
    extras["lps"] = lp.solves
    polygon = SupportPolygon(polygon.kind, polygon.vertices, polygon.A, polygon.b, method,
                             time.perf_counter() - start, polygon.clip_box, extras)
    return ConstrainedRegion(polygon, tuple(binding), lp.solves)


def constrained_margin(
    stance: Stance,
    rows: WrenchRows,
    com_xy: npt.ArrayLike,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> float:
    """The per-CoM LP oracle: max t with every scaled row relaxed by -t [N], -inf if none.

    Positive strictly inside the region, negative outside (the smallest uniform relaxation of
    the contact and extra rows that balances the CoM over `com_xy` [m], world x-y); capped at
    the weight. A cold solve through :func:`feasibility.lp.solve_lp`.
    """
    xy = np.asarray(com_xy, dtype=float).ravel()[:2]
    scaled = _scaled(stance, rows, tolerances)
    if scaled is None:
        return -np.inf
    cons, a_ub, b_ub, _, flat = scaled
    a_ub, b_ub = a_ub[~flat], b_ub[~flat]
    n6 = a_ub.shape[1]
    w0, b_mat = stance.required_contact_wrench_affine()
    cost = np.zeros(n6 + 1)
    cost[-1] = -1.0
    a_eq = np.vstack([np.hstack([cons.A_eq, np.zeros((cons.A_eq.shape[0], 1))]),
                      np.hstack([cons.contact_map, np.zeros((6, 1))])])
    res = solve_lp(cost, A_ub=np.hstack([a_ub, np.ones((a_ub.shape[0], 1))]), b_ub=b_ub,
                   A_eq=a_eq, b_eq=np.concatenate([cons.b_eq, w0 + b_mat @ xy]),
                   bounds=[(None, None)] * n6 + [(None, stance.weight)])
    if res.status is LpStatus.INFEASIBLE:
        return -np.inf
    if res.x is None:
        raise NumericalError(f"oracle LP is {res.status.value}")
    return float(res.x[-1])
