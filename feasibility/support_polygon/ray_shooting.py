r"""Static support polygon by Bretl-Lall projection of the lifted LP (incremental ray shooting).

The polygon is the projection onto the CoM's (x, y) of the lifted polytope

.. math:: \{(F_1, \dots, F_n, c_{xy}) : F_i \in P_i,\ G F = w_0 + B c_{xy}\}

where F_i is contact i's wrench (world axes), G the contact map to the world origin (3.25) and
w_0 + B c_xy the required contact wrench, affine in the CoM's horizontal position (thesis (3.52)
with tau = r x f; loads included). This is Bretl & Lall (2008), "Testing static equilibrium for
legged robots": maximising d . c_xy over the lifted polytope gives a support point of the
polygon in direction d; the inner polygon (hull of the support points) and the outer polygon
(intersection of their support half-planes) bracket the exact one.

``lp_backend="simplex"`` (the default) solves one LP, :class:`SpanLp` (the span form of the
contacts, about 8-10 rows), and walks it around the polygon (:meth:`SpanLp.walk`, a parametric
simplex): from the optimum for d = +x, each pivot brings in the column whose reduced cost turns
negative first as d turns counter-clockwise, until the optimality ranges of the bases cover the
whole circle. Consecutive support points then share a support line, so the outer polygon equals
the inner one (the Bretl-Lall gap is zero on every edge) and the vertices are LP vertices, exact
to the simplex's round-off (the tests find 1e-12 m against closed forms); vertices within
``tolerances.margin_band`` [m] of their neighbours' segment are merged, so the result is within
one ``margin_band`` (Hausdorff) of the exact polygon. If the walk fails numerically (no ratio
row, or no closure within its pivot limit) the polygon comes from Bretl-Lall shots on the same
LP instead (``extras["walk_failed"]`` says why), see below.

Bretl-Lall shots (:func:`shoot_polygon`; ``lp_backend="linprog"``, and the simplex fallback):
starting with three directions 120 degrees apart, beginning deterministically along +x, the
polygon is refined by shooting along the outward normal of the inner edge whose outer triangle
reaches farthest, until every outer apex is within ``margin_band`` of the inner polygon; merging
adds at most another band, so that polygon is within 2 ``margin_band`` of the exact one. A shot's
optimality range (simplex only) confirms edges without a further LP. ``linprog`` solves every
shot cold on HiGHS (:func:`feasibility.lp.solve_lp`) in face (H) form: slower, and an
independent check.

An empty polygon is an infeasible LP. A direction in which the polygon is unbounded (force
closure, e.g. a ceiling contact) is cut by a square clipping box of half-width ``clip_box``
around the contacts; such a polygon is UNBOUNDED and its half-planes exclude the box's sides.
A polygon with no area comes out as a POINT or a SEGMENT.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any, Literal

import numpy as np

from feasibility.exceptions import InvalidInputError, NumericalError, SolverError
from feasibility.lp import LpStatus, solve_lp
from feasibility.stance.stance import Stance
from feasibility.stance.wrench_distribution import (
    build_contact_constraints,
)
from feasibility.support_polygon.flat_ground import flat_ground_points
from feasibility.support_polygon.flat_ground_limits import flat_ground_limited_points
from feasibility.support_polygon.span_lp import SpanLp, SupportShot
from feasibility.support_polygon.support_polygon import (
    CLIP_BOX_HALF_WIDTH,
    PolygonKind,
    SupportPolygon,
)
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = [
    "CLIP_BOX_HALF_WIDTH",
    "clip_box_centre",
    "compute",
    "finish_polygon",
    "shoot_polygon",
]


MAX_SHOTS = 2000
"""Largest number of support LPs before ray shooting gives up (NumericalError)."""

_TWO_PI = 2.0 * math.pi

Support = Callable[[float, object], SupportShot]
"""A support oracle: (direction angle [rad], warm-start hint) -> SupportShot."""


def clip_box_centre(stance: Stance) -> np.ndarray:
    """Return the clipping box's centre: the mean contact position's (x, y) [m], shape (2,)."""
    x = y = 0.0
    for contact in stance.contacts:
        px, py, _ = contact.transform_contact_to_world.translation.tolist()
        x, y = x + px, y + py
    return np.array((x / len(stance.contacts), y / len(stance.contacts)))


def compute(
    stance: Stance,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
    clip_box: float = CLIP_BOX_HALF_WIDTH,
    lp_backend: Literal["simplex", "linprog"] = "simplex",
    closed_form: bool = True,
) -> SupportPolygon:
    """Return the static support polygon by Bretl-Lall ray shooting (thesis Def. 3.5).

    Contacts on one horizontal plane without fmin, fmax or loads take the exact closed form of
    :mod:`feasibility.support_polygon.flat_ground` (the hull of the contact areas), and with
    force limits or vertical loads that of
    :mod:`feasibility.support_polygon.flat_ground_limits`, unless `closed_form` is False.

    Args:
        stance: contacts, mass, gravity and loads (fmax rows make the polygon mass-dependent).
        tolerances: ``margin_band`` [m] merges vertices within it of their neighbours'
            segment; for Bretl-Lall shots it is also the accuracy goal (largest distance of the
            outer approximation from the returned inner polygon).
        clip_box: half-width [m] of the clipping box around :func:`clip_box_centre`.
        lp_backend: ``"simplex"`` (span-form LP walked around the polygon by a parametric
            simplex) or ``"linprog"`` (face-form LP on HiGHS, one cold solve per shot).
        closed_form: use the flat-ground closed form where it applies.

    Returns:
        A :class:`SupportPolygon` in world x-y [m], method ``"ray_shooting"``, ccw vertices;
        ``extras`` holds ``"lps"`` (number of support LPs: 1 for the walk), ``"pivots"``
        (simplex only, phase 1 included), ``"lp_backend"`` and, if the walk failed and shots
        replaced it, ``"walk_failed"`` (the reason); ``"path"`` is ``"flat_ground"`` when the
        closed form gave the polygon (then ``"lps"`` is 0), else ``"lp"``.

    Raises:
        InvalidInputError: a bad option or a stance without contacts.
        NumericalError: if the refinement or a simplex does not converge.
        SolverError: if HiGHS fails.
    """
    start = time.perf_counter()
    if not clip_box > 0:
        raise InvalidInputError(f"clip_box must be > 0, got {clip_box}")
    if lp_backend not in ("simplex", "linprog"):
        raise InvalidInputError(
            f"lp_backend must be one of ['linprog', 'simplex'], got {lp_backend!r}"
        )
    if not stance.contacts:
        raise InvalidInputError("stance must have at least one contact, got none")
    centre = clip_box_centre(stance)
    flat = flat_ground_points(stance) if closed_form else None
    if flat is None and closed_form:
        flat = flat_ground_limited_points(stance)
        if flat is not None and flat.shape[0] == 0:
            return SupportPolygon(PolygonKind.EMPTY, np.zeros((0, 2)), method="ray_shooting",
                                  seconds=time.perf_counter() - start,
                                  extras={"lp_backend": lp_backend, "path": "flat_ground",
                                          "lps": 0})
    if flat is not None:
        return finish_polygon(flat, tol=tolerances.margin_band, centre=centre, box=clip_box,
                              method="ray_shooting", start=start,
                              extras={"lp_backend": lp_backend, "path": "flat_ground", "lps": 0})
    if lp_backend == "simplex":
        span = SpanLp(stance, centre=centre, box=clip_box)
        hint: object = span.state
        support: Support = span.support
    else:
        face = _FaceLp(stance, centre=centre, box=clip_box)
        hint = face.feasible()
        support = face.support
    extras: dict[str, Any] = {"lp_backend": lp_backend, "path": "lp"}
    if hint is None:
        extras["lps"] = 1
        return SupportPolygon(PolygonKind.EMPTY, np.zeros((0, 2)), method="ray_shooting",
                              seconds=time.perf_counter() - start, extras=extras)
    ordered = False
    if lp_backend == "simplex":
        try:
            points, shots, ordered = span.walk(), 1, True
        except NumericalError as exc:  # round-off broke the walk: Bretl-Lall shots instead
            extras["walk_failed"] = str(exc)
    if not ordered:
        points, shots = shoot_polygon(support, tol=tolerances.margin_band, hint=hint)
    extras["lps"] = shots
    if lp_backend == "simplex":
        extras["pivots"] = span.pivots
    return finish_polygon(points, tol=tolerances.margin_band, centre=centre, box=clip_box,
                          method="ray_shooting", start=start, extras=extras, ordered=ordered)


def shoot_polygon(
    support: Support,
    *,
    tol: float,
    hint: object = None,
    max_shots: int = MAX_SHOTS,
) -> tuple[np.ndarray, int]:
    """Return support points of a compact convex set, ccw, refined until within `tol` (Bretl-Lall).

    Args:
        support: maps (angle, hint) to a :class:`SupportShot`: a point maximising
            (cos angle, sin angle) . x and the angle range [lo, hi] where it stays optimal;
            ``shot.state`` is passed back as the hint of the neighbouring shots.
        tol: accuracy goal [m]: every apex of the outer polygon is within `tol` of the inner one.
        hint: the warm-start hint of the first shot.
        max_shots: largest number of calls to `support`.

    Returns:
        The support points in ccw order of their directions (repeats and collinear points
        included), shape (k, 2), and the number of shots.

    Raises:
        NumericalError: if `max_shots` calls do not reach the accuracy goal.
    """
    ring: list[SupportShot] = []
    for k in range(3):  # deterministic start: +x, then 120 and 240 degrees
        ring.append(support(k * _TWO_PI / 3.0, ring[-1].state if ring else hint))
    angles = [0.0, _TWO_PI / 3.0, 2.0 * _TWO_PI / 3.0]
    gaps = [_gap(ring[i], ring[(i + 1) % 3], wrap=i == 2) for i in range(3)]
    shots = 3
    while True:
        i = max(range(len(gaps)), key=gaps.__getitem__)
        if gaps[i] <= tol:
            return np.array([shot.point for shot in ring]), shots
        if shots >= max_shots:
            raise NumericalError(
                f"ray shooting did not converge in {max_shots} LPs "
                f"(gap {gaps[i]:.3g} m > {tol:g} m)"
            )
        j = (i + 1) % len(ring)
        wrap = j == 0
        lo, hi = ring[i].hi, ring[j].lo + (_TWO_PI if wrap else 0.0)
        angle = _shot_angle(ring[i].point, ring[j].point, max(lo, angles[i]),
                            min(hi, angles[j] + (_TWO_PI if wrap else 0.0)))
        if angle is None:  # nothing left between the two directions
            gaps[i] = 0.0
            continue
        shot = support(angle, ring[i].state)
        shots += 1
        ring.insert(i + 1, shot)
        angles.insert(i + 1, angle)
        k = len(ring)
        gaps[i:i + 1] = [_gap(ring[i], shot, wrap=False),
                         _gap(shot, ring[(i + 2) % k], wrap=(i + 2) % k == 0)]


def finish_polygon(
    points: np.ndarray,
    *,
    tol: float,
    centre: np.ndarray,
    box: float,
    method: str,
    start: float,
    extras: dict[str, Any],
    ordered: bool = False,
) -> SupportPolygon:
    """Return the :class:`SupportPolygon` of the convex hull of boundary points.

    Vertices closer than `tol` [m] are merged and vertices within `tol` of the line through
    their neighbours are dropped; 1 point gives a POINT, 2 a SEGMENT. A polygon touching the
    clipping box (centre (2,), half-width `box` [m]) is UNBOUNDED; its half-planes (unit
    outward normals A (m, 2), offsets b [m]) leave out the box's sides.

    Args:
        points: boundary points [m], world x-y, shape (k, 2), k >= 1.
        tol: merge tolerance [m].
        centre: clipping box centre [m], shape (2,).
        box: clipping box half-width [m].
        method: the method name to record.
        start: ``time.perf_counter()`` at the start of the computation.
        extras: extra information to record.
        ordered: the points are already the ccw boundary of a convex set (repeats and
            collinear points allowed): only the simplification runs, not the hull.

    Returns:
        The polygon, vertices ccw.
    """
    points = np.asarray(points, dtype=float)
    hull = _simplify(points, tol) if ordered else _convex_hull(points, tol)
    if hull.shape[0] <= 2:
        kind = PolygonKind.POINT if hull.shape[0] == 1 else PolygonKind.SEGMENT
        return SupportPolygon(kind, hull, method=method, seconds=time.perf_counter() - start,
                              extras=extras)
    if hull.shape[0] <= _SMALL_RING:  # the same rows in plain floats (fewer calls)
        normals, offsets, reach = _edge_rows(hull.tolist(), float(centre[0]), float(centre[1]))
        unbounded = reach >= box - tol
    else:
        nxt = np.concatenate((hull[1:], hull[:1]))
        edges = nxt - hull
        normals = edges[:, ::-1] * _CW
        normals /= np.hypot(edges[:, 0], edges[:, 1])[:, None]
        offsets = np.einsum("ij,ij->i", normals, hull)
        unbounded = float(np.abs(hull - centre).max()) >= box - tol
    if unbounded:
        nxt = np.concatenate((hull[1:], hull[:1]))
        box_side = np.zeros(hull.shape[0], dtype=bool)
        for axis in (0, 1):
            for sign in (-1.0, 1.0):
                side = centre[axis] + sign * box
                box_side |= (np.abs(hull[:, axis] - side) <= tol) & (np.abs(nxt[:, axis] - side)
                                                                      <= tol)
        normals, offsets = normals[~box_side], offsets[~box_side]
    return SupportPolygon(
        PolygonKind.UNBOUNDED if unbounded else PolygonKind.BOUNDED, hull, A=normals, b=offsets,
        method=method, seconds=time.perf_counter() - start,
        clip_box=box if unbounded else None, extras=extras,
    )


_CW = np.array([1.0, -1.0])  # (e_x, e_y) -> (e_y, -e_x): the outward normal of a ccw edge


def _edge_rows(ring: list[list[float]], cx: float, cy: float
               ) -> tuple[np.ndarray, np.ndarray, float]:
    """Unit outward normals (k, 2) and offsets (k,) of a ccw ring's edges, and max |v - c|."""
    normals, offsets = [], []
    reach = 0.0
    for i, (x, y) in enumerate(ring):
        nx, ny = ring[i + 1] if i + 1 < len(ring) else ring[0]
        ex, ey = nx - x, ny - y
        h = math.hypot(ex, ey)
        ux, uy = ey / h, -ex / h
        normals.append((ux, uy))
        offsets.append(ux * x + uy * y)
        reach = max(reach, abs(x - cx), abs(y - cy))
    return np.array(normals), np.array(offsets), reach


# -- geometry helpers ---------------------------------------------------------------------------


def _gap(a: SupportShot, b: SupportShot, *, wrap: bool) -> float:
    """Distance [m] from the outer apex between two support points to their inner edge.

    The outer polygon near a support point p with optimality range [lo, hi] is bounded by the
    support lines at lo and hi through p; if a's range reaches b's, one line supports both and
    the edge [a, b] is exact.
    """
    hi, lo = a.hi, b.lo + (_TWO_PI if wrap else 0.0)
    if hi >= lo - 1e-12:
        return 0.0
    c1, s1, c2, s2 = math.cos(hi), math.sin(hi), math.cos(lo), math.sin(lo)
    det = c1 * s2 - s1 * c2
    if abs(det) < 1e-14:
        return 0.0
    ax, ay, bx, by = float(a.point[0]), float(a.point[1]), float(b.point[0]), float(b.point[1])
    h1, h2 = c1 * ax + s1 * ay, c2 * bx + s2 * by
    px, py = (h1 * s2 - s1 * h2) / det, (c1 * h2 - h1 * c2) / det  # the apex
    ex, ey = bx - ax, by - ay
    t = min(max(((px - ax) * ex + (py - ay) * ey) / max(ex * ex + ey * ey, 1e-300), 0.0), 1.0)
    return math.hypot(px - ax - t * ex, py - ay - t * ey)


def _shot_angle(p_a: np.ndarray, p_b: np.ndarray, lo: float, hi: float) -> float | None:
    """Angle of the edge's outward normal if strictly between lo and hi, else the bisector."""
    if hi - lo < 1e-12:
        return None
    ex, ey = float(p_b[0] - p_a[0]), float(p_b[1] - p_a[1])
    if math.hypot(ex, ey) > 1e-12:
        angle = math.atan2(-ex, ey)  # outward normal (e_y, -e_x) of a ccw edge
        angle = lo + (angle - lo) % _TWO_PI
        if lo < angle < hi:
            return angle
    return 0.5 * (lo + hi)


def _convex_hull(points: np.ndarray, tol: float) -> np.ndarray:
    """Convex hull, ccw, simplified: no vertex within `tol` [m] of its neighbours' segment.

    Andrew's monotone chain in plain floating point (a vertex stays only for a strict left
    turn), then the vertex closest to the segment joining its neighbours is removed while that
    distance is <= tol; 1 vertex left is a point, 2 a segment.
    """
    # lexicographic order without repeats, in plain floats (a few scalar products per point)
    xy = sorted(set(map(tuple, np.asarray(points, dtype=float).tolist())))
    pts = np.array(xy, dtype=float).reshape(-1, 2)
    if pts.shape[0] > 2:

        def half(seq: list[tuple[float, ...]]) -> list[tuple[float, ...]]:
            chain: list[tuple[float, ...]] = []
            for p in seq:
                px, py = p
                while len(chain) >= 2:
                    (ox, oy), (ax, ay) = chain[-2], chain[-1]
                    if (ax - ox) * (py - oy) - (ay - oy) * (px - ox) > 0:
                        break
                    chain.pop()
                chain.append(p)
            return chain

        pts = np.array(half(xy)[:-1] + half(xy[::-1])[:-1])
    return _simplify(pts, tol, mean=points)


def _simplify(pts: np.ndarray, tol: float, mean: np.ndarray | None = None) -> np.ndarray:
    """Drop, from a convex ccw ring, the vertices within `tol` [m] of their neighbours' segment.

    The closest such vertex goes first (a non-adjacent set per pass); 2 vertices within `tol`
    are 1; a single vertex left is the mean of `mean` (default `pts`).
    """
    source = pts if mean is None else mean
    small = 3 <= pts.shape[0] <= _SMALL_RING
    if small:
        pts = np.array(_simplify_small(pts.tolist(), tol)).reshape(-1, 2)
    while not small and pts.shape[0] >= 3:  # drop near-collinear vertices, a non-adjacent set
        dist = _distances_to_neighbours(pts)
        candidates = np.nonzero(dist <= tol)[0]
        if candidates.size == 0:
            break
        drop = np.zeros(pts.shape[0], dtype=bool)
        for i in candidates[np.argsort(dist[candidates])]:
            if not (drop[i - 1] or drop[(i + 1) % pts.shape[0]]):
                drop[i] = True
        pts = pts[~drop]
    if pts.shape[0] == 2 and np.linalg.norm(pts[1] - pts[0]) <= tol:
        pts = pts[:1]
    if pts.shape[0] == 1:
        return np.mean(source, axis=0, keepdims=True)
    return pts


_SMALL_RING = 16
"""Rings up to this many vertices are simplified in plain floats (fewer calls than numpy)."""


def _simplify_small(pts: list[list[float]], tol: float) -> list[list[float]]:
    """:func:`_simplify`'s passes on a small ring in plain floats (the same distances)."""
    while len(pts) >= 3:
        k = len(pts)
        dist = []
        for i in range(k):
            (qx, qy), (x, y), (nx, ny) = pts[i - 1], pts[i], pts[(i + 1) % k]
            ex, ey, rx, ry = nx - qx, ny - qy, x - qx, y - qy
            t = min(max((rx * ex + ry * ey) / max(ex * ex + ey * ey, 1e-300), 0.0), 1.0)
            dist.append(math.hypot(rx - t * ex, ry - t * ey))
        candidates = [i for i in range(k) if dist[i] <= tol]
        if not candidates:
            break
        drop = [False] * k
        for i in sorted(candidates, key=dist.__getitem__):
            if not (drop[i - 1] or drop[(i + 1) % k]):
                drop[i] = True
        pts = [p for p, gone in zip(pts, drop, strict=True) if not gone]
    return pts


def _distances_to_neighbours(pts: np.ndarray) -> np.ndarray:
    """Distance [m] of each vertex of a closed polygon to the segment joining its neighbours."""
    k = pts.shape[0]
    ring = np.empty((k + 2, 2))
    ring[1:-1], ring[0], ring[-1] = pts, pts[-1], pts[0]
    prev = ring[:-2]
    ex, ey = (ring[2:] - prev).T
    rx, ry = (pts - prev).T
    t = (rx * ex + ry * ey) / np.maximum(ex * ex + ey * ey, 1e-300)
    np.clip(t, 0.0, 1.0, out=t)
    return np.hypot(rx - t * ex, ry - t * ey)


# -- the face-form support LP (lp_backend="linprog") --------------------------------------------


class _FaceLp:
    """max d . c_xy over the lifted polytope in face form, one cold HiGHS solve per shot."""

    def __init__(self, stance: Stance, *, centre: np.ndarray, box: float) -> None:
        cons = build_contact_constraints(stance)
        w0, b_mat = stance.required_contact_wrench_affine()
        n6 = 6 * cons.n_contacts
        self._n = n6 + 2
        self._a_ub = np.hstack([cons.A_ub, np.zeros((cons.A_ub.shape[0], 2))])
        self._b_ub = np.array(cons.b_ub)
        self._a_eq = np.vstack([np.hstack([cons.A_eq, np.zeros((cons.A_eq.shape[0], 2))]),
                                np.hstack([cons.contact_map, -b_mat])])
        self._b_eq = np.concatenate([cons.b_eq, w0])
        self._bounds = [(None, None)] * n6 + [(float(centre[k] - box), float(centre[k] + box))
                                               for k in (0, 1)]

    def feasible(self) -> bool | None:
        """True if some CoM balances, else None."""
        res = solve_lp(np.zeros(self._n), A_ub=self._a_ub, b_ub=self._b_ub, A_eq=self._a_eq,
                       b_eq=self._b_eq, bounds=self._bounds)
        return True if res.status is LpStatus.OPTIMAL else None

    def support(self, angle: float, _hint: object = None) -> SupportShot:
        """The support point in direction `angle`, optimal range [angle, angle] (no warm start)."""
        cost = np.zeros(self._n)
        cost[-2:] = [-math.cos(angle), -math.sin(angle)]
        res = solve_lp(cost, A_ub=self._a_ub, b_ub=self._b_ub, A_eq=self._a_eq,
                       b_eq=self._b_eq, bounds=self._bounds)
        if res.status is not LpStatus.OPTIMAL or res.x is None:
            raise SolverError(f"support LP of the ray shooting is {res.status.value}")
        return SupportShot(point=np.array(res.x[-2:]), lo=angle, hi=angle, state=None)
