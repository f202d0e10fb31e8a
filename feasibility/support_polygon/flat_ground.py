"""Closed-form support polygon of contacts on one horizontal plane (thesis Sec. 3.6, Fig. 3.10).

When every contact lies in the same horizontal plane with its normal along +z, fmin = 0, no
fmax and no external loads, the static polygon is the convex hull of the contact areas. Proof
sketch: gravity has no horizontal component, so the horizontal contact forces sum to zero; about
any point of the plane their moments then have no horizontal part, and (3.52) leaves
c_xy = sum_i f_zi p_i / sum_i f_zi with p_i the CoP of contact i, which ranges over its area
(rectangle, polygon or point) for any f_zi >= 0. Friction does not enter. Contacts at different
heights, tilted, with fmin > 0 (the polygon shrinks, thesis-ch3 notes section 8), fmax (it depends
on the mass) or loads fall outside this case and go to the LP methods.
"""

from __future__ import annotations

import math

import numpy as np

from feasibility.stance.stance import Stance

__all__ = ["FLAT_TOLERANCE", "flat_ground_points", "plane_areas"]

FLAT_TOLERANCE = 1e-12
"""Largest |n_x|, |n_y| of a contact normal and height spread [m] (relative to the contact
spread, at least 1 m) for the closed form to apply."""


def plane_areas(stance: Stance) -> list[np.ndarray] | None:
    """Return each contact's force points in world x-y [m] (shape (k_i, 2)), or None.

    None unless every contact lies in one horizontal plane with its normal along +z (within
    ``FLAT_TOLERANCE``); limits and loads are not looked at.
    """
    corners = []
    low, high = math.inf, -math.inf
    for contact in stance.contacts:
        nx, ny, nz = contact.transform_contact_to_world.rotation[:, 2].tolist()
        if max(abs(nx), abs(ny)) > FLAT_TOLERANCE or nz <= 0.0:
            return None
        world = contact.world_force_points()
        z = world[:, 2].tolist()
        low, high = min(low, *z), max(high, *z)
        corners.append(world[:, :2])
    xy = np.concatenate(corners)
    scale = max(1.0, float((xy.max(axis=0) - xy.min(axis=0)).max()))
    if high - low > FLAT_TOLERANCE * scale:
        return None
    return corners


def flat_ground_points(stance: Stance) -> np.ndarray | None:
    """Return the world x-y [m] of every contact's area corners, shape (k, 2), or None.

    None when the closed form does not apply; otherwise the convex hull of the points is the
    static support polygon.
    """
    if stance.loads:
        return None
    if any(c.fmin != 0.0 or c.fmax is not None for c in stance.contacts):
        return None
    areas = plane_areas(stance)
    return None if areas is None else np.concatenate(areas)
