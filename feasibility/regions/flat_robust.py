r"""Closed-form acceleration and robust regions of contacts on one horizontal plane (ZMP).

For the stances of :func:`~feasibility.support_polygon.flat_ground.flat_ground_points` (every
contact on the plane z = z0, normal +z, fmin = 0, no fmax, no loads) with the CoM at height z
and gravito-inertial acceleration g - a (g_z - a_z < 0), the required force is
f = -m (g - a) = f_z (u, 1) with u = (g - a)_xy / (g - a)_z. If the uniform ratio u is inside
every contact's friction cone at each of its force points (each point force f_z (u, 1), with its
moment about the contact origin, satisfies the contact's face rows), any vertical distribution
can carry f, and balance reduces to the ZMP c_xy - (z - z0) u lying in the hull H of the
contact areas (the moments about the plane come from the normal forces only; tau_z balances
because (ZMP - c_xy) x u = 0). So

.. math:: S(a, z) = H + (z - z_0) u(a), \qquad
          S_{robust}(Q, z) = \bigcap_k (H + s_k) = \{p : n_e . p \le b_e + \min_k n_e . s_k\}

for H = {n_e . p <= b_e}: the hull's rows moved in by the box corners' shifts s_k (the Minkowski
difference of H and the shifts' hull). When u fails a face row this module gives no answer and
the LP methods run (the friction then shapes the region).
"""

from __future__ import annotations

import numpy as np

from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.stance.stance import Stance
from feasibility.support_polygon.flat_ground import FLAT_TOLERANCE, flat_ground_points
from feasibility.support_polygon.ray_shooting import clip_box_centre, finish_polygon
from feasibility.support_polygon.support_polygon import CLIP_BOX_HALF_WIDTH, PolygonKind

__all__ = ["FRICTION_TOLERANCE", "flat_robust_rows"]

FRICTION_TOLERANCE = 1e-12
"""A face row may exceed 0 by this (relative to the wrench's norm) for u to count as inside."""


def _friction_holds(stance: Stance, ratios: np.ndarray) -> bool:
    """Whether each point force f_z (u_k, 1) satisfies every contact's face rows, every k."""
    forces = np.column_stack([ratios, np.ones(ratios.shape[0])])  # world, per unit f_z (k, 3)
    for contact in stance.contacts:
        face = contact.face_matrix()
        rotation = contact.transform_contact_to_world.rotation
        local = forces @ rotation  # R^T f for each k, (k, 3)
        points = contact.force_points()  # contact frame (p, 3)
        moments = np.cross(points[:, None, :], local[None, :, :])  # (p, k, 3)
        wrenches = np.concatenate([np.broadcast_to(local, moments.shape), moments], axis=2)
        flat = wrenches.reshape(-1, 6)
        size = FRICTION_TOLERANCE * np.linalg.norm(flat, axis=1)
        if np.any(flat @ face.A.T > size[:, None]):
            return False
        if face.A_eq.shape[0] and np.any(np.abs(flat @ face.A_eq.T) > size[:, None]):
            return False
    return True


def flat_robust_rows(stance: Stance, accelerations: np.ndarray, height: float
                     ) -> tuple[HPolyhedron, np.ndarray] | None:
    """The closed-form region's rows on world (x, y) [m], and each row's binding corner.

    Args:
        stance: contacts, mass, gravity (no loads for the closed form).
        accelerations: CoM accelerations a_k [m/s^2], world axes, shape (k, 3); each has
            (g - a_k)_z < 0 (checked by the caller).
        height: CoM height z [m], world.

    Returns:
        (H-form {p : A p <= b}: the hull's edges with offsets b_e + min_k n_e . s_k, the index
        of the minimising acceleration per row), or None where the closed form does not apply
        (not one horizontal plane, fmin, fmax, loads, a hull without area, or a ratio u_k
        outside a friction cone).
    """
    points = flat_ground_points(stance)
    if points is None:
        return None
    hull = finish_polygon(points, tol=FLAT_TOLERANCE, centre=clip_box_centre(stance),
                          box=CLIP_BOX_HALF_WIDTH, method="flat_ground", start=0.0, extras={})
    if hull.kind is not PolygonKind.BOUNDED or hull.A is None or hull.b is None:
        return None
    effective = stance.gravity[None, :] - accelerations  # g - a_k, (k, 3)
    ratios = effective[:, :2] / effective[:, 2:3]  # u_k = f_xy / f_z of the required force
    if not _friction_holds(stance, ratios):
        return None
    first = stance.contacts[0]
    z0 = float(first.transform_contact_to_world.apply(first.force_points())[0, 2])
    shifts = (float(height) - z0) * ratios  # c_xy = ZMP + (z - z0) u_k
    moved = hull.A @ shifts.T  # (edges, k): n_e . s_k
    owner = moved.argmin(axis=1)
    return HPolyhedron(hull.A, hull.b + moved.min(axis=1)), owner
