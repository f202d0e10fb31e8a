"""A flat convex polygonal contact with a friction pyramid at each vertex (thesis A10).

The thesis formulates only rectangles ((3.42), rotational friction needs length > width) and
names polygons as "more general" without a model (thesis-ch3.md A10). This model is the vertex
base-vector one (Hyon & Cheng 2006; Caron et al. 2015 for rectangles): the wrench set is the cone
of the pyramid edges placed at every vertex, with torques tau = r x f about the contact origin.
Its face form is our double description (v_to_h) of that span form; with friction 0 it is the
CoP polygon (3.32) with f_x = f_y = tau_z = 0 as equality rows.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np
import numpy.typing as npt

from feasibility.contacts.contact import (
    FRICTIONLESS_EQUALITIES,
    Contact,
    cone_rows_by_double_description,
    cop_polygon_rows,
    point_force_generators,
    pyramid_forces,
)
from feasibility.contacts.friction_pyramid import PyramidSpec
from feasibility.exceptions import InvalidInputError
from feasibility.spatial import Transform

__all__ = ["PolygonContact"]

_TURN_TOL = 1e-12
"""Smallest accepted |e_j x e_{j+1}| / (|e_j| |e_{j+1}|) at a vertex: rejects straight angles."""


def _check_polygon(vertices: npt.ArrayLike) -> np.ndarray:
    """Return a read-only (k, 2) copy of a strictly convex ccw polygon, or raise."""
    v = np.array(vertices, dtype=float, copy=True)
    if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 3:
        raise InvalidInputError(
            f"Expected vertices to have shape (k, 2) with k >= 3 but got {v.shape}"
        )
    if not np.all(np.isfinite(v)):
        raise InvalidInputError("vertices must be finite")
    e = np.roll(v, -1, axis=0) - v  # e[j] = v[j+1] - v[j]
    lengths = np.linalg.norm(e, axis=1)
    if np.any(lengths == 0):
        j = int(np.flatnonzero(lengths == 0)[0])
        raise InvalidInputError(f"vertices must be distinct, got vertex {j} repeated")
    e_prev = np.roll(e, 1, axis=0)  # edge arriving at vertex j
    cross = (e_prev[:, 0] * e[:, 1] - e_prev[:, 1] * e[:, 0]) / (
        np.roll(lengths, 1) * lengths
    )
    if np.any(cross <= _TURN_TOL):
        j = int(np.flatnonzero(cross <= _TURN_TOL)[0])
        raise InvalidInputError(
            "vertices must form a strictly convex polygon in counter-clockwise order, got a "
            f"{'straight' if abs(cross[j]) <= _TURN_TOL else 'clockwise'} turn at vertex {j}"
        )
    dot = np.sum(e_prev * e, axis=1)
    winding = float(np.sum(np.arctan2(cross * np.roll(lengths, 1) * lengths, dot)))
    if winding > 3 * np.pi:  # all left turns but wound more than once (e.g. a pentagram)
        raise InvalidInputError(
            "vertices must form a simple convex polygon, got one that winds "
            f"{winding / (2 * np.pi):.0f} times"
        )
    v.setflags(write=False)
    return v


class PolygonContact(Contact):
    """A flat convex polygon patch with a friction pyramid at every vertex.

    Attributes (besides :class:`Contact`'s):
        vertices: strictly convex polygon [m], counter-clockwise seen from +z, in the contact
            plane (z = 0 of the contact frame), shape (k, 2), read-only copy.
    """

    def __init__(
        self,
        name: str,
        transform_contact_to_world: Transform,
        *,
        vertices: npt.ArrayLike,
        friction: float,
        pyramid: PyramidSpec,
        fmin: float = 0.0,
        fmax: float | None = None,
    ) -> None:
        super().__init__(name, transform_contact_to_world, friction=friction, pyramid=pyramid,
                         fmin=fmin, fmax=fmax)
        self._vertices = _check_polygon(vertices)

    @property
    def vertices(self) -> np.ndarray:
        """Polygon vertices [m], ccw, contact frame, shape (k, 2) (read-only)."""
        return self._vertices

    def force_points(self) -> np.ndarray:
        """Return the vertices as points (x, y, 0) [m] in the contact frame, shape (k, 3)."""
        return np.column_stack([self._vertices, np.zeros(self._vertices.shape[0])])

    @cached_property
    def _generators(self) -> np.ndarray:
        return point_force_generators(self._vertices,
                                      pyramid_forces(self._pyramid, self._friction))

    def _cone_rows(self) -> tuple[np.ndarray, np.ndarray]:
        if self._friction == 0:
            return cop_polygon_rows(self._vertices), FRICTIONLESS_EQUALITIES.copy()
        return cone_rows_by_double_description(self._generators)

    def _cone_generators(self) -> np.ndarray:
        return self._generators.copy()
