"""Support polygon by slicing P(A, b) at the static gravity wrench (thesis 3.52-3.56).

S_SP = {c_xy : A w(c) <= b, A_eq w(c) = b_eq}, w(c) = w0 + W c_xy the contact wrench that holds
the robot (and its loads) statically with the CoM above c_xy. This is (3.53) with the "∪" read
as "∩" (A5) and (3.55)/(3.56) with the physical torque sign tau = c x (m g e_z) (A1): with
f_min = 0 and no loads, w(c) = m g (0, 0, 1, c_y, -c_x, 0).

The 2-D H-form is converted to vertices with our own double description, which also tells an
empty polygon, a point, a segment and an unbounded one apart exactly.
"""

from __future__ import annotations

import time

import numpy as np

from feasibility.polyhedra.double_description import h_to_v
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.projection import affine_slice
from feasibility.polyhedra.redundancy import canonical_h
from feasibility.stance.stance import Stance
from feasibility.stance.wrench_set import StanceWrenchSet, build_stance_wrench_set
from feasibility.support_polygon.support_polygon import (
    CLIP_BOX_HALF_WIDTH,
    PolygonKind,
    SupportPolygon,
    polygon_from_halfplanes,
)
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["compute", "polygon_from_h2", "slice_wrench_set"]



def slice_wrench_set(stance: Stance, wrench_set: StanceWrenchSet) -> HPolyhedron:
    """Return S_SP in H-form: rows on the CoM's world (x, y) [m] (3.55)/(3.56), not pruned."""
    w0, w_xy = stance.required_contact_wrench_affine()
    return affine_slice(wrench_set.h, w_xy, w0)


def polygon_from_h2(h2: HPolyhedron, *, centre: np.ndarray, method: str, seconds: float,
                    tolerances: Tolerances = DEFAULT_TOLERANCES) -> SupportPolygon:
    """Classify and draw a 2-D polygon given in H-form (world x-y [m]).

    Returns:
        A :class:`SupportPolygon` with ccw vertices; an unbounded polygon is clipped to the square
        of half-width ``CLIP_BOX_HALF_WIDTH`` around `centre` for its vertex list, and keeps its
        exact half-planes.
    """
    v = h_to_v(h2, tolerances=tolerances)
    if v.is_empty:
        return SupportPolygon(PolygonKind.EMPTY, np.zeros((0, 2)), h2.A, h2.b, method, seconds)
    canon = h2.normalized()
    if v.rays.shape[0] or v.lines.shape[0]:
        a = np.vstack([canon.A, canon.A_eq, -canon.A_eq])
        b = np.concatenate([canon.b, canon.b_eq, -canon.b_eq])
        verts = polygon_from_halfplanes(a, b, box=CLIP_BOX_HALF_WIDTH, centre=centre)
        return SupportPolygon(PolygonKind.UNBOUNDED, verts, canon.A, canon.b, method, seconds,
                              clip_box=CLIP_BOX_HALF_WIDTH)
    verts = ccw_order(v.vertices)
    kind = {1: PolygonKind.POINT, 2: PolygonKind.SEGMENT}.get(verts.shape[0], PolygonKind.BOUNDED)
    if kind is PolygonKind.BOUNDED:
        minimal = canonical_h(h2, tolerances=tolerances)
        return SupportPolygon(kind, verts, minimal.A, minimal.b, method, seconds)
    return SupportPolygon(kind, verts, None, None, method, seconds)


def ccw_order(points: np.ndarray) -> np.ndarray:
    """Sort the vertices of a convex polygon counter-clockwise around their centroid."""
    if points.shape[0] <= 2:
        return points
    centre = points.mean(axis=0)
    angles = np.arctan2(points[:, 1] - centre[1], points[:, 0] - centre[0])
    return points[np.argsort(angles)]


def compute(stance: Stance, *, tolerances: Tolerances = DEFAULT_TOLERANCES,
            wrench_set: StanceWrenchSet | None = None) -> SupportPolygon:
    """Support polygon of a stance by slicing its wrench set P(A, b) (3.52-3.56).

    Args:
        stance: contacts, mass, gravity (along -z) and loads.
        tolerances: numerical thresholds.
        wrench_set: a precomputed P(A, b) of this stance (built here otherwise).

    Returns:
        The polygon in world x-y [m]; ``extras`` holds the wrench set and the step timings [s].
    """
    t0 = time.perf_counter()
    ws = wrench_set if wrench_set is not None else build_stance_wrench_set(
        stance, tolerances=tolerances)
    t1 = time.perf_counter()
    h2 = slice_wrench_set(stance, ws)
    centre = np.array([c.position[:2] for c in stance.contacts]).mean(axis=0)
    polygon = polygon_from_h2(h2, centre=centre, method="slice", seconds=0.0,
                              tolerances=tolerances)
    t2 = time.perf_counter()
    return SupportPolygon(polygon.kind, polygon.vertices, polygon.A, polygon.b, "slice", t2 - t0,
                          polygon.clip_box,
                          {"wrench_set": ws, "seconds": {"wrench_set": t1 - t0, "slice": t2 - t1}})
