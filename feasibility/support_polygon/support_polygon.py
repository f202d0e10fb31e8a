"""The static support polygon type (thesis Def. 3.5, eqs. 3.52-3.56) and 2-D helpers."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError

__all__ = [
    "CLIP_BOX_HALF_WIDTH",
    "PolygonKind",
    "SupportPolygon",
    "polygon_area",
    "polygon_from_halfplanes",
]

CLIP_BOX_HALF_WIDTH = 5.0
"""Half-width [m] of the square, centred on the contacts, that clips the drawing of an unbounded
polygon (every method uses it, so they clip alike)."""


class PolygonKind(enum.Enum):
    """Shape class of a support polygon."""

    EMPTY = "empty"
    POINT = "point"
    SEGMENT = "segment"
    BOUNDED = "bounded"  # a polygon with area
    UNBOUNDED = "unbounded"  # e.g. the whole plane under force closure


@dataclass(frozen=True)
class SupportPolygon:
    """Horizontal CoM positions for which the stance can balance statically.

    S_SP = {(x, y) : A (x, y) <= b} in the world frame (z up), in metres.

    Attributes:
        kind: EMPTY, POINT, SEGMENT, BOUNDED or UNBOUNDED.
        vertices: counter-clockwise vertices [m], world x-y, shape (k, 2); for an unbounded
            polygon these are the vertices of its part inside the clipping box.
        A: half-plane normals (unit rows), shape (m, 2), or None when the method gives none.
        b: half-plane offsets [m], shape (m,), or None.
        method: which method produced it ("slice", "ray_shooting" or "lp").
        seconds: wall time of the computation [s].
        clip_box: half-width [m] of the box centred on the contacts used to clip an unbounded
            polygon, or None when nothing was clipped.
    """

    kind: PolygonKind
    vertices: np.ndarray
    A: np.ndarray | None = None
    b: np.ndarray | None = None
    method: str = ""
    seconds: float = 0.0
    clip_box: float | None = None
    extras: dict[str, Any] = field(default_factory=dict, compare=False)

    @property
    def empty(self) -> bool:
        """True when no CoM position balances."""
        return self.kind is PolygonKind.EMPTY

    @property
    def bounded(self) -> bool:
        """True unless the polygon is unbounded."""
        return self.kind is not PolygonKind.UNBOUNDED

    @property
    def area(self) -> float:
        """Area [m^2] (of the clipped part when unbounded; 0 for empty, point, segment)."""
        return polygon_area(self.vertices) if self.vertices.shape[0] >= 3 else 0.0

    def contains(self, point: npt.ArrayLike, *, tol: float = 1e-9) -> bool:
        """Whether a horizontal point [m] lies in the polygon within `tol` [m]."""
        return self.signed_distance(point) >= -tol

    def signed_distance(self, point: npt.ArrayLike) -> float:
        """Signed distance [m] from a world x-y point to the polygon boundary, positive inside.

        Uses the half-planes when known (exact for unbounded polygons too); otherwise the edges of
        the ccw vertex list. An empty polygon gives -inf.
        """
        p = np.asarray(point, dtype=float).ravel()[:2]
        if self.kind is PolygonKind.EMPTY:
            return -np.inf
        if self.A is not None and self.b is not None and self.kind in (
            PolygonKind.BOUNDED, PolygonKind.UNBOUNDED
        ):
            if self.A.shape[0] == 0:
                return np.inf
            slack = self.b - self.A @ p
            if np.all(slack >= 0):
                return float(slack.min())
            return -_distance_to_convex(self.vertices, p)
        inside_margin = _inside_margin(self.vertices, p)
        if inside_margin is not None:
            return inside_margin
        return -_distance_to_convex(self.vertices, p)


def polygon_area(vertices: np.ndarray) -> float:
    """Shoelace area [m^2] of a ccw polygon, vertices shape (k, 2)."""
    x, y = vertices[:, 0], vertices[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def _inside_margin(vertices: np.ndarray, p: np.ndarray) -> float | None:
    """Distance to the nearest edge if p is inside a ccw polygon with area, else None."""
    if vertices.shape[0] < 3:
        return None
    edges = np.roll(vertices, -1, axis=0) - vertices
    normals = np.column_stack([edges[:, 1], -edges[:, 0]])  # outward for ccw
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    slack = np.einsum("ij,ij->i", normals, vertices - p)
    return float(slack.min()) if np.all(slack >= 0) else None


def _distance_to_convex(vertices: np.ndarray, p: np.ndarray) -> float:
    """Euclidean distance [m] from p to a convex polygon/segment/point given by its vertices."""
    if vertices.shape[0] == 1:
        return float(np.linalg.norm(p - vertices[0]))
    best = np.inf
    k = vertices.shape[0]
    for i in range(k if k > 2 else 1):
        a, b = vertices[i], vertices[(i + 1) % k]
        ab = b - a
        t = np.clip(np.dot(p - a, ab) / max(np.dot(ab, ab), 1e-300), 0.0, 1.0)
        best = min(best, float(np.linalg.norm(p - (a + t * ab))))
    return best


def polygon_from_halfplanes(a: np.ndarray, b: np.ndarray, *, box: float, centre: np.ndarray,
                            tol: float = 1e-12) -> np.ndarray:
    """Vertices (ccw, shape (k, 2)) of {p : a p <= b} clipped to the square |p - centre| <= box.

    Exact 2-D half-plane clipping (Sutherland-Hodgman on the square), no LP involved.
    """
    if a.ndim != 2 or a.shape[1] != 2:
        raise InvalidInputError(f"Expected a to have shape (m, 2) but got {a.shape}")
    poly = centre + box * np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
    for normal, offset in zip(a, b, strict=True):
        if poly.shape[0] == 0:
            break
        values = poly @ normal - offset
        out = []
        k = poly.shape[0]
        for i in range(k):
            cur, nxt = poly[i], poly[(i + 1) % k]
            vc, vn = values[i], values[(i + 1) % k]
            if vc <= tol:
                out.append(cur)
            if (vc < -tol and vn > tol) or (vc > tol and vn < -tol):
                out.append(cur + (vc / (vc - vn)) * (nxt - cur))
        poly = np.array(out).reshape(-1, 2)
    return _dedupe(poly, tol=1e-12)


def _dedupe(points: np.ndarray, tol: float) -> np.ndarray:
    if points.shape[0] == 0:
        return points
    keep = [points[0]]
    for p in points[1:]:
        if np.linalg.norm(p - keep[-1]) > tol:
            keep.append(p)
    if len(keep) > 1 and np.linalg.norm(keep[0] - keep[-1]) <= tol:
        keep.pop()
    return np.array(keep)
