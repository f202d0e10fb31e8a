"""`PolygonGuard`: MCB-PC's protection that keeps the CoM set point inside the support polygon.

The thesis's energy-tank experiment (6.4.5) fell when the passive mode had moved the CoM set
point forward to the support polygon's edge: moving set points passivates the supports but can
drive the CoM out of static balance, and the thesis adds no protection. Ours: the set point
velocity's horizontal component is cut so that the set point stays inside the static support
polygon shrunk by `margin` (every half-plane n_j . p <= h_j - margin):

* at a half-plane it would cross, the outward normal component n_j . v is removed (the set
  point slides along the edge);
* if it would still move out across one (a corner), the horizontal velocity is zero.

The vertical component is never cut. A cut DoF's injected power is then not passivated: the
guard trades passivity for balance and reports every step it acted (``clipped``).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

__all__ = ["PolygonGuard"]


class PolygonGuard:
    """Half-planes of a convex polygon shrunk by a margin, cutting set point velocities.

    Args:
        vertices: the static support polygon's vertices (k, 2) [m], world x-y, counter-clockwise
            (:class:`~feasibility.support_polygon.SupportPolygon`'s order), k >= 3.
        margin: [m] >= 0, how far inside the edges the set point stays.
    """

    def __init__(self, vertices: npt.ArrayLike, margin: float) -> None:
        v = np.asarray(vertices, dtype=float).reshape(-1, 2)
        if v.shape[0] < 3:
            raise ValueError("the support polygon needs at least 3 vertices")
        if margin < 0.0:
            raise ValueError(f"margin must be >= 0 m, got {margin}")
        edges = np.roll(v, -1, axis=0) - v
        lengths = np.linalg.norm(edges, axis=1)
        keep = lengths > 1e-9
        v, edges, lengths = v[keep], edges[keep], lengths[keep]
        # outward normals of a counter-clockwise polygon: the edge turned clockwise
        self.normals = np.stack([edges[:, 1], -edges[:, 0]], axis=1) / lengths[:, None]
        self.offsets = np.einsum("ij,ij->i", self.normals, v) - margin
        self.margin = float(margin)

    def distance(self, point: npt.ArrayLike) -> float:
        """Return min_j (h_j - margin - n_j . p) [m]: > 0 inside the shrunk polygon."""
        p = np.asarray(point, dtype=float)[:2]
        return float(np.min(self.offsets - self.normals @ p))

    def cut(self, position: npt.ArrayLike, velocity: npt.ArrayLike, dt: float
            ) -> tuple[np.ndarray, bool]:
        """Return (velocity (3,), clipped) so that position + velocity dt stays inside.

        Args:
            position: the CoM set point (3,) [m], world frame.
            velocity: its proposed velocity (3,) [m/s].
            dt: the step [s].
        """
        v = np.array(velocity, dtype=float)
        p = np.asarray(position, dtype=float)[:2]
        clipped = False
        for j in np.flatnonzero(self.normals @ (p + v[:2] * dt) > self.offsets):
            outward = float(self.normals[j] @ v[:2])
            if outward > 0.0:
                v[:2] -= outward * self.normals[j]
                clipped = True
        crossing = self.normals @ (p + v[:2] * dt) > self.offsets
        if np.any(self.normals[crossing] @ v[:2] > 0.0):  # a corner: still moving out
            v[:2] = 0.0
            clipped = True
        return v, clipped
