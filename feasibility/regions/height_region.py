r"""The region over a range of CoM heights: a 3-D polytope and its horizontal sections.

For accelerations a_k (one, or the corners of a box) the requirement w(c, a_k) is affine in
the CoM's (x, y, z) (:func:`~feasibility.regions.gravito_inertial.gravito_inertial_affine_3d`),
so the CoM positions feasible for all of them with z in [z1, z2] form one 3-D polytope

.. math:: \{c : A (w_0(a_k) + W(a_k) c) \le b\ \forall k,\ z_1 \le c_z \le z_2\}

(the 3-D robust region of Audren & Kheddar 2018 for a box). Its vertices come from our double
description; each section at a height z is :mod:`feasibility.regions.robust_region`'s polygon.
With a = 0 alone the requirement has no z term (gravity is vertical) and the polytope is a
prism over the static polygon: heights matter once the CoM must accelerate sideways.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

import numpy as np

from feasibility.exceptions import InvalidInputError, NumericalError
from feasibility.polyhedra.double_description import h_to_v
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.projection import affine_slice
from feasibility.regions.gravito_inertial import gravito_inertial_affine_3d
from feasibility.regions.planar_h import polygon_of_h2
from feasibility.stance.stance import Stance
from feasibility.stance.wrench_set import StanceWrenchSet, build_stance_wrench_set
from feasibility.support_polygon.ray_shooting import clip_box_centre
from feasibility.support_polygon.support_polygon import SupportPolygon
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["HeightRegion", "height_region"]


@dataclass(frozen=True)
class HeightRegion:
    """CoM positions [m], world frame, feasible over a range of heights.

    Attributes:
        h: the 3-D polytope in H-form on (x, y, z) [m].
        vertices: its vertices [m], shape (k, 3) (empty when the polytope is empty).
        sections: (height [m], polygon in world x-y [m]) at each requested height.
        accelerations: the accelerations [m/s^2] it holds for, shape (j, 3).
        seconds: wall time [s].
        vertices_error: why the vertices could not be enumerated (a numerically ambiguous
            double description), else None; the sections are exact either way.
    """

    h: HPolyhedron
    vertices: np.ndarray
    sections: tuple[tuple[float, SupportPolygon], ...]
    accelerations: np.ndarray
    seconds: float
    vertices_error: str | None = None


def height_region(
    stance: Stance,
    accelerations: np.ndarray,
    z_range: tuple[float, float],
    *,
    sections: int = 5,
    wrench_set: StanceWrenchSet | None = None,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> HeightRegion:
    """Return the 3-D region for CoM heights in `z_range` [m] and its `sections` cross-sections.

    Args:
        stance: contacts, mass, gravity, loads.
        accelerations: CoM accelerations [m/s^2] to hold for, shape (j, 3) (a box's corners,
            or (0, 0, 0) for static balance).
        z_range: (z1, z2) [m], world heights, z1 <= z2.
        sections: number of equally spaced heights from z1 to z2 (at least 1).
        wrench_set: the stance's P(A, b) if already built.
        tolerances: numerical thresholds.

    Raises:
        InvalidInputError: a bad range or section count.
    """
    start = time.perf_counter()
    z1, z2 = (float(z) for z in z_range)
    if not (np.isfinite(z1) and np.isfinite(z2) and z1 <= z2):
        raise InvalidInputError(f"heights must be finite with z1 <= z2, got {z_range}")
    if sections < 1:
        raise InvalidInputError(f"sections must be >= 1, got {sections}")
    acc = np.atleast_2d(np.asarray(accelerations, dtype=float))
    ws = wrench_set if wrench_set is not None else build_stance_wrench_set(
        stance, tolerances=tolerances)
    a_rows, b_rows, a_eq, b_eq = [], [], [], []
    for a in acc:
        w0, w = gravito_inertial_affine_3d(stance, a)
        h3 = affine_slice(ws.h, w, w0)
        a_rows.append(h3.A)
        b_rows.append(h3.b)
        a_eq.append(h3.A_eq)
        b_eq.append(h3.b_eq)
    a_rows.append(np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]]))
    b_rows.append(np.array([z2, -z1]))
    h3 = HPolyhedron(np.vstack(a_rows), np.concatenate(b_rows), np.vstack(a_eq),
                     np.concatenate(b_eq), dim=3)
    centre = clip_box_centre(stance)
    cuts = []
    for z in np.linspace(z1, z2, sections) if sections > 1 else [z1]:
        h2 = affine_slice(h3, np.eye(3)[:, :2], np.array([0.0, 0.0, z]))
        cuts.append((float(z), polygon_of_h2(h2, centre=centre, tol=tolerances.margin_band,
                                             method="height_section",
                                             start=time.perf_counter(), extras={})))
    vertices, error = _vertices(h3, tolerances)
    return HeightRegion(h3, vertices, tuple(cuts), acc, time.perf_counter() - start, error)


VERTEX_TOLERANCES = {"zero": 1e-10, "ambiguous": 1e-9}
"""Incidence thresholds of the 3-D vertex enumeration: the corners of a box stack planes that
pass within 1e-12 (relative) of one vertex, inside the default ambiguity band; here a plane
within 1e-10 of a vertex (1e-10 m on a metre-sized region) goes through it."""


def _vertices(h3: HPolyhedron, tolerances: Tolerances) -> tuple[np.ndarray, str | None]:
    """The polytope's vertices by our double description, or none and the reason it failed."""
    loose = dataclasses.replace(tolerances, **VERTEX_TOLERANCES)
    try:
        v = h_to_v(_pruned(h3), tolerances=loose)
    except NumericalError as exc:
        return np.zeros((0, 3)), str(exc)
    return (v.vertices if not v.is_empty else np.zeros((0, 3))), None


def _pruned(h3: HPolyhedron) -> HPolyhedron:
    """Unit rows without duplicates (the box corners share many facets) for the double description.

    Rows whose normal is round-off (|a| ~ 1e-13 against ~30: rows of P on f_x, f_y, tau_z
    only) are dropped, and entries below 1e-12 set to zero; normalised, such a row is a random
    direction, and with them our double description returned a single vertex for a prism.
    """
    a = np.vstack([h3.A, h3.A_eq, -h3.A_eq]) if h3.A_eq.shape[0] else h3.A
    b = np.concatenate([h3.b, h3.b_eq, -h3.b_eq]) if h3.A_eq.shape[0] else h3.b
    norms = np.linalg.norm(a, axis=1)
    keep = norms > 1e-9 * max(float(norms.max()), 1e-300)  # round-off rows (|a| ~ 1e-13) out
    rows = np.column_stack([a[keep] / norms[keep, None], b[keep] / norms[keep]])
    rows[np.abs(rows) < 1e-12] = 0.0  # round-off z entries (1e-17) of a = 0 rows upset the DD
    unique = np.unique(np.round(rows, 12), axis=0)
    return HPolyhedron(unique[:, :3], unique[:, 3])
