r"""Which corners of an acceleration box a stance needs walked: the others are implied.

Without loads the required wrench is m ((a - g), c x (a - g)) = L(c) h with h = a - g, linear
in h for a fixed CoM c, so the accelerations a stance can hold at c form the convex set
G(c) = {h : L(c) h in W} (W the contacts' wrench set). Two structures of W make corners
redundant (box corners; h_z = a_z - g_z > 0 at every corner):

- a cone (every contact fmin = 0, no fmax): G(c) is a convex cone, so only the direction of h
  counts, i.e. the ratio u = h_xy / h_z, and a corner whose u lies in the hull of the other
  corners' u is implied. Of the 8 corners of a box |a| <= A the 4 at the lowest a_z (largest
  |u|) remain.
- upward closed (fmin > 0 allowed, no fmax): W = cone ∩ {f_z,i >= fmin_i}, so lambda W ⊂ W
  for lambda >= 1 and G(c) is closed under scaling up. If the box's (a_x, a_y) range contains
  0, a top corner h+ = (x, y, z_hi) is lambda (x / lambda, y / lambda, z_lo) with
  lambda = z_hi / z_lo > 1, and (x / lambda, y / lambda, z_lo) lies on the bottom face, in the
  hull of its corners: the 4 bottom corners imply the top ones.

fmax (W bounded) or a load (the requirement no longer linear in h) leaves every corner.
"""

from __future__ import annotations

import numpy as np

from feasibility.stance.stance import Stance

__all__ = ["needed_corners"]


def _left(o: tuple[float, float], a: tuple[float, float], p: tuple[float, float]) -> float:
    return (a[0] - o[0]) * (p[1] - o[1]) - (a[1] - o[1]) * (p[0] - o[0])


def _extreme_ratios(ratios: list[list[float]]) -> list[int]:
    """Indices of the corners whose u is a vertex of the hull of all u (one per distinct u)."""
    first: dict[tuple[float, float], int] = {}
    for k, u in enumerate(ratios):
        first.setdefault((u[0], u[1]), k)
    points = sorted(first)
    if len(points) <= 2:
        return sorted(first.values())

    def half(seq: list[tuple[float, float]]) -> list[tuple[float, float]]:
        chain: list[tuple[float, float]] = []
        for p in seq:
            while len(chain) >= 2 and _left(chain[-2], chain[-1], p) <= 0.0:
                chain.pop()
            chain.append(p)
        return chain

    return sorted(first[p] for p in half(points)[:-1] + half(points[::-1])[:-1])


def _bottom_face(accelerations: np.ndarray) -> list[int] | None:
    """The corners at the lowest a_z, if the corners are a box whose (a_x, a_y) range holds 0."""
    z = accelerations[:, 2]
    low, high = float(z.min()), float(z.max())
    if low == high:
        return None
    bottom = {tuple(a) for a in accelerations[z == low, :2].tolist()}
    top = {tuple(a) for a in accelerations[z == high, :2].tolist()}
    xy = accelerations[:, :2]
    if bottom != top or np.any(xy.min(axis=0) > 0.0) or np.any(xy.max(axis=0) < 0.0):
        return None
    return np.flatnonzero(z == low).tolist()


def needed_corners(stance: Stance, accelerations: np.ndarray) -> np.ndarray:
    """Indices into `accelerations` (the corners of a box, (k, 3) [m/s^2]) to be walked.

    Returns every index unless the module docstring's structures make some corners implied.
    """
    every = np.arange(accelerations.shape[0])
    if stance.loads or any(c.fmax is not None for c in stance.contacts):
        return every
    if all(c.fmin == 0.0 for c in stance.contacts):
        effective = stance.gravity[None, :] - accelerations
        return np.array(_extreme_ratios((effective[:, :2] / effective[:, 2:3]).tolist()))
    bottom = _bottom_face(accelerations)
    return every if bottom is None else np.array(bottom)
