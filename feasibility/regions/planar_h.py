"""A 2-D H-form {p : A p <= b, A_eq p = b_eq} to a SupportPolygon, by exact half-plane clipping.

The stacked slices of the robust and height regions have many (mostly redundant) rows; the
double description with LP pruning that :func:`feasibility.support_polygon.slicing.polygon_from_h2`
runs costs seconds on them, while clipping the square of half-width ``clip_box`` by each
half-plane (Sutherland-Hodgman, :func:`polygon_from_halfplanes`) costs O(rows x vertices).
Rows are scaled to unit normals first; a row with a zero normal is vacuous (b >= 0) or empties
the set. The boundary then goes through :func:`finish_polygon` (the ray-shooting clean-up), so
vertices within ``margin_band`` of their neighbours' segment merge.
"""

from __future__ import annotations

import numpy as np

from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.support_polygon.ray_shooting import finish_polygon
from feasibility.support_polygon.support_polygon import (
    CLIP_BOX_HALF_WIDTH,
    PolygonKind,
    SupportPolygon,
    polygon_from_halfplanes,
)

__all__ = ["polygon_of_h2"]

ZERO_NORMAL = 1e-9
"""Rows whose normal is below this (relative to the largest row norm) have no direction: the
slices of P leave rows of round-off size (1e-13 against 30) from facets on f_x, f_y, tau_z."""


def polygon_of_h2(h2: HPolyhedron, *, centre: np.ndarray, tol: float, method: str, start: float,
                  extras: dict, box: float = CLIP_BOX_HALF_WIDTH) -> SupportPolygon:
    """Return the polygon of a 2-D H-form (world x-y [m]) clipped to the box around `centre`.

    Args:
        h2: rows on (x, y) [m].
        centre: clipping box centre [m], shape (2,).
        tol: merge tolerance [m] (``margin_band``).
        method: the method name recorded on the result.
        start: ``time.perf_counter()`` at the start of the computation.
        extras: recorded on the result.
        box: clipping box half-width [m].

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
    vertices = polygon_from_halfplanes(a, b, box=box, centre=np.asarray(centre, float))
    if vertices.shape[0] == 0:
        return _empty(method, start, extras)
    return finish_polygon(vertices, tol=tol, centre=centre, box=box, method=method, start=start,
                          extras=extras, ordered=True)


def _empty(method: str, start: float, extras: dict) -> SupportPolygon:
    import time

    return SupportPolygon(PolygonKind.EMPTY, np.zeros((0, 2)), method=method,
                          seconds=time.perf_counter() - start, extras=extras)
