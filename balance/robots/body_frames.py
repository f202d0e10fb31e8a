"""Contact frames on body parts other than soles and hands: shin plates, toe-off (7.3.2, 9.1.2).

* Knee/shin plate (thesis 7.3.2 E4): a 6-D rectangle on the flat front of the shin, TORO's
  3 x 18 cm scaled to the robot by the length ratio (m / 76.4 kg)^(1/3) (:func:`shin_plate_extent`).
  Its x axis runs up the shin (towards the knee, i.e. forward when kneeling, as a sole's x), z
  (into the robot) against the shin's outward normal.
* Toe-off (9.1.2, Henze et al. 2019): the rear foot's sole frame shifted by d_toe along its x to
  the front edge of the sole, then tilted by beta_toe about its y so that z is the floor normal
  while the heel is lifted by beta_toe (:func:`toe_off_frame`). Its degrees of freedom are split:
  z translation is supported (a frictionless point contact, 3.44), the other 5 are held by a
  Cartesian compliance (``compliant_axes``).
"""

from __future__ import annotations

import math

import numpy as np

from balance.robots.profile import ContactFrame
from feasibility.spatial import Transform, matrix_to_quat_wxyz

__all__ = ["TORO_MASS", "TORO_SHIN_PLATE", "TOE_OFF_COMPLIANT_AXES", "frame_on_surface",
           "length_scale", "shin_plate_extent", "toe_off_frame"]

TORO_MASS = 76.4
"""TORO's mass [kg] (thesis Ch. 5), the reference of every scaled body-contact size."""
TORO_SHIN_PLATE = (0.18, 0.03)
"""TORO's flat shin area [m] (length, width), thesis 7.3.2 E4."""
TOE_OFF_COMPLIANT_AXES = (0, 1, 3, 4, 5)
"""Toe-off: x, y translation and the three rotations are compliant, z translation supported."""


def length_scale(mass: float) -> float:
    """Return (mass / 76.4 kg)^(1/3): TORO's lengths scaled to a robot of `mass` [kg]."""
    return (mass / TORO_MASS) ** (1.0 / 3.0)


def shin_plate_extent(mass: float) -> tuple[tuple[float, float], tuple[float, float]]:
    """Return the shin plate's (extent_x, extent_y) [m], centred: TORO's 18 x 3 cm scaled."""
    s = length_scale(mass)
    half_x, half_y = 0.5 * TORO_SHIN_PLATE[0] * s, 0.5 * TORO_SHIN_PLATE[1] * s
    return (-half_x, half_x), (-half_y, half_y)


def frame_on_surface(point: tuple[float, float, float], outward: tuple[float, float, float],
                     along: tuple[float, float, float]) -> tuple[tuple[float, float, float],
                                                                 tuple[float, float, float, float]]:
    """Return (translation, quat_wxyz) of a frame at `point` with z = -`outward` (into the body).

    x is `along` made orthogonal to z; all vectors in the body frame (normalised here).
    """
    z = -np.asarray(outward, float)
    z /= np.linalg.norm(z)
    x = np.asarray(along, float)
    x = x - (x @ z) * z
    x /= np.linalg.norm(x)
    rotation = np.column_stack([x, np.cross(z, x), z])
    quat = matrix_to_quat_wxyz(rotation)
    return (tuple(float(v) for v in point),  # type: ignore[return-value]
            tuple(float(v) for v in quat))


def toe_off_frame(foot: ContactFrame, *, name: str, d_toe: float, beta_toe: float
                  ) -> ContactFrame:
    """Return the toe-off frame of sole `foot` (9.1.2): shifted by `d_toe` [m], tilted `beta_toe`.

    The origin is the sole frame's origin moved `d_toe` along the sole's x (to the front edge);
    the axes are the sole's turned by -`beta_toe` [rad] about its y, so that z is the floor
    normal when the foot pitches toe-down (heel up) by `beta_toe`. A point frame whose
    ``compliant_axes`` are :data:`TOE_OFF_COMPLIANT_AXES` (only z is supported).
    """
    sole = foot.transform_frame_to_body
    tilt = Transform.from_quat_wxyz(translation=(d_toe, 0.0, 0.0),
                                    quat_wxyz=(math.cos(-beta_toe / 2), 0.0,
                                               math.sin(-beta_toe / 2), 0.0))
    pose = sole.compose(tilt)
    return ContactFrame(name=name, body=foot.body,
                        translation=tuple(float(v) for v in pose.translation),
                        quat_wxyz=tuple(float(v) for v in matrix_to_quat_wxyz(pose.rotation)),
                        kind="point", compliant_axes=TOE_OFF_COMPLIANT_AXES)
