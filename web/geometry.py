"""Pure geometry for drawing: outlines as triangle fans, closed loops as segments, pyramids.

Everything here is numpy in, float32/uint32 arrays out (what Viser sends), no GUI calls, so the
shapes the viewer draws are tested without a browser.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from scenes.contacts import SceneContact

__all__ = [
    "CONE_HEIGHT",
    "PATCH_THICKNESS",
    "POINT_PATCH_RADIUS",
    "closed_loop_segments",
    "fan_mesh",
    "patch_outline",
    "pyramid_mesh",
    "slab_mesh",
]

CONE_HEIGHT = 0.12
"""Height [m] of the drawn friction pyramid along the contact normal."""
POINT_PATCH_RADIUS = 0.02
"""Radius [m] of the disc drawn for a point contact."""
PATCH_THICKNESS = 0.004
"""Lift [m] of a patch above its surface along the contact normal, to avoid z-fighting."""


def patch_outline(contact: SceneContact) -> np.ndarray:
    """Outline [m] of the drawn patch in the contact frame, shape (k, 2), ccw.

    A point contact is drawn as a small 12-gon of radius :data:`POINT_PATCH_RADIUS`.
    """
    if not contact.has_area:
        angles = np.linspace(0.0, 2 * np.pi, 12, endpoint=False)
        return POINT_PATCH_RADIUS * np.column_stack([np.cos(angles), np.sin(angles)])
    return contact.outline_in_contact_frame()


def fan_mesh(outline: npt.ArrayLike, *, z: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Triangulate a convex outline (k, 2) at height `z` [m] into (vertices (k+1, 3), faces).

    The first vertex is the centroid; faces wind ccw seen from +z. Fewer than 3 points give an
    empty mesh (vertices (0, 3), faces (0, 3)).
    """
    pts = np.asarray(outline, dtype=float).reshape(-1, 2)
    if pts.shape[0] < 3:
        return np.zeros((0, 3), np.float32), np.zeros((0, 3), np.uint32)
    k = pts.shape[0]
    vertices = np.vstack([pts.mean(axis=0), pts])
    vertices = np.column_stack([vertices, np.full(k + 1, z)])
    faces = np.array([[0, 1 + i, 1 + (i + 1) % k] for i in range(k)], dtype=np.uint32)
    return vertices.astype(np.float32), faces


def slab_mesh(outline: npt.ArrayLike, *, margin: float, depth: float
              ) -> tuple[np.ndarray, np.ndarray]:
    """A box under a patch: the outline's bounding box grown by `margin` [m], `depth` [m] deep.

    Returns:
        (vertices (8, 3) [m] in the contact frame, top face at z = 0, faces (12, 3)).
    """
    pts = np.asarray(outline, dtype=float).reshape(-1, 2)
    (x0, y0), (x1, y1) = pts.min(axis=0) - margin, pts.max(axis=0) + margin
    corners = np.array([[x, y, z] for z in (-depth, 0.0) for y in (y0, y1) for x in (x0, x1)])
    faces = np.array([[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
                      [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]],
                     dtype=np.uint32)
    return corners.astype(np.float32), faces


def closed_loop_segments(points: npt.ArrayLike, *, z: float) -> np.ndarray:
    """Segments (k, 2, 3) [m] joining ccw points (k, 2) into a closed loop at height `z`.

    Zero points give (0, 2, 3); one point gives one zero-length segment; two points one segment.
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    k = pts.shape[0]
    if k == 0:
        return np.zeros((0, 2, 3), np.float32)
    starts = np.column_stack([pts, np.full(k, z)])
    ends = np.roll(starts, -1, axis=0) if k > 2 else starts[::-1]
    segments = np.stack([starts, ends], axis=1)
    return (segments[:1] if k <= 2 else segments).astype(np.float32)


def pyramid_mesh(generators: npt.ArrayLike, *, height: float = CONE_HEIGHT
                 ) -> tuple[np.ndarray, np.ndarray]:
    """The friction pyramid drawn as a mesh: apex at the contact origin, edges along generators.

    Args:
        generators: (n, 3) edge directions in the contact frame (z = 1 components, (3.37)).
        height: length [m] along the normal at which the base is drawn.

    Returns:
        (vertices (n + 1, 3) [m] in the contact frame, side faces (n, 3)).
    """
    gens = np.asarray(generators, dtype=float).reshape(-1, 3)
    gens = gens / np.maximum(gens[:, 2:3], 1e-12)
    order = np.argsort(np.arctan2(gens[:, 1], gens[:, 0]))
    base = height * gens[order]
    vertices = np.vstack([np.zeros(3), base])
    n = base.shape[0]
    faces = np.array([[0, 1 + i, 1 + (i + 1) % n] for i in range(n)], dtype=np.uint32)
    return vertices.astype(np.float32), faces
