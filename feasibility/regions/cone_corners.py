r"""Which corners of an acceleration box a cone stance needs: those of extreme force direction.

A stance whose contacts are cones (fmin = 0, no fmax) and that carries no load holds the CoM at
c for the acceleration a iff the required wrench m ((a - g), c x (a - g)) lies in the contact
wrench cone; the cone is invariant under positive scaling, so only the direction of a - g
counts, i.e. the ratio u = (g - a)_xy / (g - a)_z (with (g - a)_z < 0). For a fixed c the
feasible u form a convex set (a section of a convex cone), so a corner whose u lies in the hull
of the other corners' u is implied by them and need not be walked: of the 8 corners of a box
|a| <= A only the 4 at the lowest a_z (the largest |u|) remain. Stances with fmin, fmax or
loads are not cones; for them every corner counts.
"""

from __future__ import annotations

import numpy as np

from feasibility.stance.stance import Stance

__all__ = ["needed_corners"]


def _left(o: tuple[float, float], a: tuple[float, float], p: tuple[float, float]) -> float:
    return (a[0] - o[0]) * (p[1] - o[1]) - (a[1] - o[1]) * (p[0] - o[0])


def needed_corners(stance: Stance, accelerations: np.ndarray) -> np.ndarray:
    """Indices into `accelerations` (k, 3) [m/s^2] of the corners that must be walked.

    Returns every index unless the stance is a cone stance (module docstring); then the
    corners whose force ratio u is a vertex of the hull of all u (one index per distinct u).
    """
    if stance.loads or any(c.fmin != 0.0 or c.fmax is not None for c in stance.contacts):
        return np.arange(accelerations.shape[0])
    effective = stance.gravity[None, :] - accelerations
    ratios = (effective[:, :2] / effective[:, 2:3]).tolist()
    first: dict[tuple[float, float], int] = {}
    for k, u in enumerate(ratios):
        first.setdefault((u[0], u[1]), k)
    points = sorted(first)
    if len(points) <= 2:
        return np.array(sorted(first.values()))

    def half(seq: list[tuple[float, float]]) -> list[tuple[float, float]]:
        chain: list[tuple[float, float]] = []
        for p in seq:
            while len(chain) >= 2 and _left(chain[-2], chain[-1], p) <= 0.0:
                chain.pop()
            chain.append(p)
        return chain

    hull = half(points)[:-1] + half(points[::-1])[:-1]
    return np.array(sorted(first[p] for p in hull))
