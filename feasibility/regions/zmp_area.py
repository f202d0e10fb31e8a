r"""ZMP support area for a CoM position (Caron, Pham & Nakamura 2017).

With the CoM fixed at c and a vertical acceleration a_z, the horizontal accelerations a_xy the
contacts can produce form a polygon: the slice of P(A, b) at w(c, a) (affine in a for a fixed
c, :mod:`feasibility.regions.gravito_inertial`). The gravito-inertial wrench of a has its ZMP on
the plane z = z0 at

.. math:: p_{xy} = c_{xy} - \frac{c_z - z_0}{|g| + a_z} a_{xy}

an affine image, so the ZMP support area is that polygon mapped point by point. On flat ground
with friction to spare it is the hull of the contact areas (the tests' closed form); friction
and non-coplanar contacts make it depend on c.
"""

from __future__ import annotations

import time

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError
from feasibility.polyhedra.projection import affine_slice
from feasibility.regions.gravito_inertial import gravito_inertial_affine_3d
from feasibility.regions.planar_h import polygon_of_h2
from feasibility.stance.stance import Stance
from feasibility.stance.wrench_set import StanceWrenchSet, build_stance_wrench_set
from feasibility.support_polygon.ray_shooting import finish_polygon
from feasibility.support_polygon.support_polygon import SupportPolygon
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["zmp_support_area"]


def zmp_support_area(
    stance: Stance,
    com: npt.ArrayLike,
    *,
    plane_height: float | None = None,
    vertical_acceleration: float = 0.0,
    wrench_set: StanceWrenchSet | None = None,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> SupportPolygon:
    """Return the ZMP support area [m] (world x-y on the plane z = z0) for the CoM at `com`.

    Args:
        stance: contacts, mass, gravity, loads.
        com: CoM [m], world frame, shape (3,), above the plane.
        plane_height: z0 [m]; default the lowest contact height (the ground).
        vertical_acceleration: a_z [m/s^2] of the CoM.
        wrench_set: the stance's P(A, b) if already built.
        tolerances: numerical thresholds.

    Returns:
        A :class:`SupportPolygon`, method ``"zmp"``; ``extras["accelerations"]`` holds the
        feasible horizontal accelerations' polygon [m/s^2] (ccw vertices).
    """
    start = time.perf_counter()
    c = np.asarray(com, dtype=float).ravel()
    if c.shape != (3,) or not np.all(np.isfinite(c)):
        raise InvalidInputError(f"com must be three finite numbers [m], got {c.tolist()}")
    z0 = (float(min(ct.position[2] for ct in stance.contacts)) if plane_height is None
          else float(plane_height))
    if not c[2] > z0:
        raise InvalidInputError(f"the CoM height {c[2]:g} m must be above the ZMP plane {z0:g} m")
    ws = wrench_set if wrench_set is not None else build_stance_wrench_set(
        stance, tolerances=tolerances)
    a0 = np.array([0.0, 0.0, vertical_acceleration])
    w0, w = gravito_inertial_affine_3d(stance, a0)
    origin = w0 + w @ c
    m = stance.mass
    basis = np.zeros((6, 2))  # d w / d a_x, d a_y: m (e_k, c x e_k)
    for k in range(2):
        e = np.zeros(3)
        e[k] = 1.0
        basis[:3, k] = m * e
        basis[3:, k] = m * np.cross(c, e)
    scale = (c[2] - z0) / (abs(stance.gravity[2]) + vertical_acceleration)
    accels = polygon_of_h2(affine_slice(ws.h, basis, origin), centre=np.zeros(2),
                           tol=tolerances.margin_band / scale, method="zmp_accelerations",
                           start=start, extras={}, box=50.0)
    if accels.empty:
        return SupportPolygon(accels.kind, accels.vertices, method="zmp",
                              seconds=time.perf_counter() - start,
                              extras={"accelerations": accels.vertices, "plane_height": z0})
    zmp = c[:2] - scale * accels.vertices  # a point reflection and a scaling: still ccw
    return finish_polygon(zmp, tol=tolerances.margin_band, centre=c[:2], box=50.0 * scale,
                          method="zmp", start=start, ordered=True,
                          extras={"accelerations": accels.vertices, "plane_height": z0})
