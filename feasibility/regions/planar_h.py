"""A 2-D H-form {p : A p <= b, A_eq p = b_eq} to a SupportPolygon, by exact half-plane clipping.

The stacked slices of the robust and height regions have many (mostly redundant) rows; the
double description with LP pruning that :func:`feasibility.support_polygon.slicing.polygon_from_h2`
runs costs seconds on them, while clipping the square of half-width ``clip_box`` by each
half-plane (Sutherland-Hodgman, :func:`clip_square`) costs O(rows x vertices).
Rows are scaled to unit normals first; a row with a zero normal is vacuous (b >= 0) or empties
the set. The boundary then goes through :func:`finish_polygon` (the ray-shooting clean-up), so
vertices within ``margin_band`` of their neighbours' segment merge.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.support_polygon.ray_shooting import finish_polygon
from feasibility.support_polygon.support_polygon import (
    CLIP_BOX_HALF_WIDTH,
    PolygonKind,
    SupportPolygon,
)

__all__ = ["clip_square", "polygon_of_h2"]

ZERO_NORMAL = 1e-9
"""Rows whose normal is below this (relative to the largest row norm) have no direction: the
slices of P leave rows of round-off size (1e-13 against 30) from facets on f_x, f_y, tau_z."""


def polygon_of_h2(h2: HPolyhedron, *, centre: np.ndarray, tol: float, method: str, start: float,
                  extras: dict[str, Any], box: float = CLIP_BOX_HALF_WIDTH,
                  interior: np.ndarray | None = None) -> SupportPolygon:
    """Return the polygon of a 2-D H-form (world x-y [m]) clipped to the box around `centre`.

    With a point `interior` that every row holds strictly (slack above ``INTERIOR_SLACK``),
    the rows are intersected by polar duality (:func:`intersect_around`) instead of clipping;
    the polygon is the same.

    Args:
        h2: rows on (x, y) [m].
        centre: clipping box centre [m], shape (2,).
        tol: merge tolerance [m] (``margin_band``).
        method: the method name recorded on the result.
        start: ``time.perf_counter()`` at the start of the computation.
        extras: recorded on the result.
        box: clipping box half-width [m].
        interior: a candidate point [m] strictly inside every row, or None (then clipping).

    Returns:
        A :class:`SupportPolygon`: EMPTY, POINT, SEGMENT, BOUNDED or (touching the box)
        UNBOUNDED, vertices ccw.
    """
    biggest = max([float(np.linalg.norm(m, axis=1).max()) for m in (h2.A, h2.A_eq) if m.size]
                  + [1e-300])
    rows = []
    for a, b, slack in ((h2.A, h2.b, 0.0), (h2.A_eq, h2.b_eq, tol), (-h2.A_eq, -h2.b_eq, tol)):
        norms = np.linalg.norm(a, axis=1)
        flat = norms <= ZERO_NORMAL * biggest
        if np.any(b[flat] < -tol):  # 0 <= b < 0 (an equality 0 = b != 0 fails on one side)
            return _empty(method, start, extras)
        keep = ~flat  # equalities are loosened by tol, so that clipping keeps the segment
        rows.append((a[keep] / norms[keep, None], b[keep] / norms[keep] + slack))
    a = np.vstack([r[0] for r in rows])
    b = np.concatenate([r[1] for r in rows])
    vertices = None
    if interior is not None and not h2.A_eq.shape[0]:
        vertices = intersect_around(a, b, np.asarray(interior, float), box=box,
                                    centre=np.asarray(centre, float))
    if vertices is None:
        vertices = clip_square(a, b, box=box, centre=np.asarray(centre, float))
    if vertices.shape[0] == 0:
        return _empty(method, start, extras)
    return finish_polygon(vertices, tol=tol, centre=centre, box=box, method=method, start=start,
                          extras=extras, ordered=True)


def _empty(method: str, start: float, extras: dict[str, Any]) -> SupportPolygon:
    import time

    return SupportPolygon(PolygonKind.EMPTY, np.zeros((0, 2)), method=method,
                          seconds=time.perf_counter() - start, extras=extras)


def clip_square(a: np.ndarray, b: np.ndarray, *, box: float, centre: np.ndarray,
                tol: float = 1e-12) -> np.ndarray:
    """Vertices (ccw) of {p : a p <= b} in the square |p - centre| <= box, unit rows `a`.

    As :func:`feasibility.support_polygon.support_polygon.polygon_from_halfplanes`, with the
    rows sorted most restrictive first (smallest offset from `centre`) and a row that cuts no
    vertex skipped by one product: the stacked slices are mostly redundant, and the polygon is
    small after the first few rows.
    """
    order = np.argsort(b - a @ centre)
    poly = centre + box * np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
    for k in order.tolist():
        if poly.shape[0] == 0:
            break
        if float((poly @ a[k]).max()) > b[k] + tol:
            poly = _cut(poly, a[k], b[k], tol)
    return poly


def _cut(poly: np.ndarray, normal: np.ndarray, offset: float, tol: float) -> np.ndarray:
    """One Sutherland-Hodgman step: the part of a convex ccw polygon with normal . p <= offset."""
    values = poly @ normal - offset
    out = []
    k = poly.shape[0]
    for i in range(k):
        vc, vn = values[i], values[(i + 1) % k]
        if vc <= tol:
            out.append(poly[i])
        if (vc < -tol and vn > tol) or (vc > tol and vn < -tol):
            out.append(poly[i] + (vc / (vc - vn)) * (poly[(i + 1) % k] - poly[i]))
    if not out:
        return np.zeros((0, 2))
    pts = np.array(out)
    keep = np.r_[True, np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-12]
    pts = pts[keep]
    if pts.shape[0] > 1 and np.linalg.norm(pts[0] - pts[-1]) <= 1e-12:
        pts = pts[:-1]
    return pts


INTERIOR_SLACK = 1e-9
"""Smallest slack [m] of every row at the interior point for :func:`intersect_around`."""


def intersect_around(a: np.ndarray, b: np.ndarray, interior: np.ndarray, *, box: float,
                     centre: np.ndarray) -> np.ndarray | None:
    """Vertices (ccw) of {p : a p <= b} within the square, by polar duality about `interior`.

    With o strictly inside every row (slacks s_i = b_i - a_i . o > 0), {p : a_i (p - o) <= s_i}
    is the polar of the points q_i = a_i / s_i: its irredundant rows are the vertices of
    conv{q_i} (monotone chain, O(rows log rows)), and consecutive hull vertices q_i, q_j meet
    at the polygon vertex x with q_i . x = q_j . x = 1. The square's four rows join the others.
    Returns None when a slack is below ``INTERIOR_SLACK`` (the caller clips instead).
    """
    square = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])
    a = np.vstack([a, square])
    b = np.concatenate([b, square @ centre + box])
    slack = b - a @ interior
    if not float(slack.min()) > INTERIOR_SLACK:
        return None
    q = a / slack[:, None]
    order = np.lexsort((q[:, 1], q[:, 0])).tolist()
    pts = q.tolist()

    def chain(indices: list[int]) -> list[int]:
        out: list[int] = []
        for i in indices:
            px, py = pts[i]
            while len(out) >= 2:
                ox, oy = pts[out[-2]]
                ax, ay = pts[out[-1]]
                if (ax - ox) * (py - oy) - (ay - oy) * (px - ox) > 0.0:
                    break
                out.pop()
            out.append(i)
        return out

    ring = chain(order)[:-1] + chain(order[::-1])[:-1]
    if len(ring) < 3:
        return None
    qa = q[ring]
    qb = np.roll(qa, -1, axis=0)
    det = qa[:, 0] * qb[:, 1] - qa[:, 1] * qb[:, 0]
    if not float(np.abs(det).min()) > 0.0:
        return None
    x = np.column_stack([qb[:, 1] - qa[:, 1], qa[:, 0] - qb[:, 0]]) / det[:, None]
    return x + interior
