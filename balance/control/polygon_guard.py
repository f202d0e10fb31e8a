"""`PolygonGuard`: MCB-PC's protection that keeps the CoM set point inside the support polygon.

The thesis's energy-tank experiment (6.4.5) fell when the passive mode had moved the CoM set
point forward to the support polygon's edge: moving set points passivates the supports but can
drive the CoM out of static balance, and the thesis adds no protection. Ours: the set point
velocity's horizontal component is cut so that the set point stays inside the static support
polygon shrunk by `margin` (every half-plane n_j . p <= h_j - margin):

* toward each edge the outward speed n_j . v is at most the set point's distance to the shrunk
  edge over a time constant (0.3 s): it slows down and stops at the edge, so that the CoM
  following it arrives without momentum (a hard stop at the edge let the CoM overshoot it and
  the G1 fell: tests/balance/test_mcb_pc_guard.py); along the edge it slides freely;
* where the cuts of two edges do not suffice (a corner), the horizontal velocity is zero.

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
        time_constant: [s] > 0 of the approach to an edge (the set point's outward speed is at
            most its distance to the shrunk edge over this).
    """

    def __init__(self, vertices: npt.ArrayLike, margin: float, time_constant: float = 0.3
                 ) -> None:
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
        if not time_constant > 0.0:
            raise ValueError(f"time_constant must be > 0 s, got {time_constant}")
        self.time_constant = float(time_constant)
        self._rows = [(float(n[0]), float(n[1]), float(h))
                      for n, h in zip(self.normals, self.offsets, strict=True)]

    def distance(self, point: npt.ArrayLike) -> float:
        """Return min_j (h_j - margin - n_j . p) [m]: > 0 inside the shrunk polygon."""
        p = np.asarray(point, dtype=float)[:2]
        return float(np.min(self.offsets - self.normals @ p))

    def cut(self, position: npt.ArrayLike, velocity: npt.ArrayLike, dt: float
            ) -> tuple[np.ndarray, bool]:
        """Return (velocity (3,), clipped): the set point slows down toward the shrunk edges.

        Toward each half-plane the outward speed n_j . v is limited to s_j / `time_constant`
        (s_j = h_j - margin - n_j . p, the slack; 0 outside), so that the set point approaches
        an edge exponentially and stops at it (a CoM tracking it arrives with no momentum);
        where two limits bind together (a corner) and the velocity still leaves, the horizontal
        velocity is zero. The vertical component is never cut.

        Args:
            position: the CoM set point (3,) [m], world frame.
            velocity: its proposed velocity (3,) [m/s].
            dt: the step [s] (the limit is at least the slack / dt stop).
        """
        v = np.array(velocity, dtype=float)
        px, py = np.asarray(position, dtype=float)[:2].tolist()
        vx, vy = v[:2].tolist()
        tau = max(self.time_constant, dt)
        rows = self._rows
        allowed = [max(h - nx * px - ny * py, 0.0) / tau for nx, ny, h in rows]
        clipped = False
        for (nx, ny, _), limit in zip(rows, allowed, strict=True):
            excess = nx * vx + ny * vy - limit
            if excess > 0.0:
                vx, vy = vx - excess * nx, vy - excess * ny
                clipped = True
        if any(nx * vx + ny * vy > limit + 1e-12
               for (nx, ny, _), limit in zip(rows, allowed, strict=True)):
            vx = vy = 0.0  # a corner: still moving out
            clipped = True
        v[0], v[1] = vx, vy
        return v, clipped
