r"""The gravito-inertial wrench: the contact wrench a CoM acceleration requires (Caron et al. 2015).

With the CoM at c, accelerating at a, and no rate of change of the angular momentum about the
CoM, Newton-Euler gives the total contact wrench about the world origin (world axes):

.. math:: w(c, a) = (m (a - g),\ c \times m (a - g)) - w_{loads}

which is the static requirement of :meth:`Stance.required_contact_wrench` with gravity g
replaced by the *gravito-inertial* acceleration g - a. For a fixed a it is affine in the CoM's
(x, y, z); unlike the static case (a = 0, gravity along -z) the CoM height enters once a has a
horizontal part, so the region depends on the height (:mod:`feasibility.regions.height_region`).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError
from feasibility.stance.stance import Stance

__all__ = ["AcceleratedStance", "as_acceleration", "gravito_inertial_affine",
           "gravito_inertial_affine_3d"]


def as_acceleration(value: npt.ArrayLike, name: str = "acceleration") -> np.ndarray:
    """Return a finite (3,) acceleration [m/s^2] (InvalidInputError otherwise)."""
    arr = np.array(value, dtype=float).ravel()
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise InvalidInputError(f"{name} must be three finite numbers [m/s^2], got {arr.tolist()}")
    return arr


def gravito_inertial_affine_3d(stance: Stance, acceleration: npt.ArrayLike
                               ) -> tuple[np.ndarray, np.ndarray]:
    """The required contact wrench as an affine function of the CoM's (x, y, z).

    Returns:
        (w0 (6,), W (6, 3)): w(c, a) = w0 + W c, (f [N], tau [N·m]) about the world origin,
        world axes; W's columns are -(e_k x m (g - a)) in the torque rows.

    Raises:
        InvalidInputError: if the gravito-inertial force m (a - g) does not push up (a_z <= g_z):
            no contact that only pushes can then hold the robot, and the region is not defined.
    """
    a = as_acceleration(acceleration)
    g_eff = stance.gravity - a
    if not g_eff[2] < 0.0:
        raise InvalidInputError(
            f"vertical acceleration {a[2]:g} m/s^2 cancels gravity ({stance.gravity[2]:g}): "
            "the CoM would be in free fall")
    f = stance.mass * g_eff  # the gravito-inertial "weight"
    w0 = np.zeros(6)
    w0[:3] = -f
    if stance.loads:
        w0 -= stance.load_wrench_at_origin()
    fx, fy, fz = f.tolist()
    w = np.zeros((6, 3))  # column k: tau = -(e_k x f), written out
    w[3:, 0] = (0.0, fz, -fy)
    w[3:, 1] = (-fz, 0.0, fx)
    w[3:, 2] = (fy, -fx, 0.0)
    return w0, w


def gravito_inertial_affine(stance: Stance, acceleration: npt.ArrayLike, height: float
                            ) -> tuple[np.ndarray, np.ndarray]:
    """The required contact wrench as an affine function of the CoM's (x, y) at height `height`.

    Returns:
        (w0 (6,), W (6, 2)) with w = w0 + W (c_x, c_y), about the world origin, world axes, for
        the CoM at world height `height` [m] accelerating at `acceleration` [m/s^2].
    """
    if not np.isfinite(height):
        raise InvalidInputError(f"height must be finite, got {height}")
    w0, w = gravito_inertial_affine_3d(stance, acceleration)
    return w0 + w[:, 2] * float(height), w[:, :2].copy()


class AcceleratedStance(Stance):
    """A stance whose CoM, at a fixed height, accelerates at a fixed a (a view for the solvers).

    Its :meth:`required_contact_wrench_affine` and :meth:`required_contact_wrench` are the
    gravito-inertial ones, so every support polygon method that reads the requirement through
    them (the LP oracle, ray shooting with ``closed_form=False``, slicing) computes the
    acceleration region. ``gravity`` stays the true gravity; ``weight`` is m |g - a|.
    """

    acceleration: np.ndarray
    height: float

    def __init__(self, stance: Stance, acceleration: npt.ArrayLike, height: float) -> None:
        super().__init__(stance.contacts, mass=stance.mass, gravity=stance.gravity,
                         loads=stance.loads)
        a = as_acceleration(acceleration)
        a.setflags(write=False)
        gravito_inertial_affine(stance, a, height)  # validates
        object.__setattr__(self, "acceleration", a)
        object.__setattr__(self, "height", float(height))

    @property
    def weight(self) -> float:
        """Gravito-inertial weight m |g - a| [N]."""
        return self.mass * float(np.linalg.norm(self.gravity - self.acceleration))

    def required_contact_wrench(self, com: npt.ArrayLike) -> np.ndarray:
        """w(c, a) about the world origin (module docstring); the CoM's z is used as given."""
        c = np.array(com, dtype=float).ravel()
        w0, w = gravito_inertial_affine_3d(self, self.acceleration)
        return w0 + w @ c

    def required_contact_wrench_affine(self) -> tuple[np.ndarray, np.ndarray]:
        """(w0, W) with w = w0 + W (c_x, c_y) at the stance's CoM height (module docstring)."""
        return gravito_inertial_affine(self, self.acceleration, self.height)
