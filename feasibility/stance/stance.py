"""The geometry side of a scene: contacts, mass, gravity and external loads (no I/O)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from feasibility.contacts.contact import Contact
from feasibility.exceptions import InvalidInputError

__all__ = ["ExternalLoad", "Stance"]


def _vec(value: npt.ArrayLike, name: str, n: int) -> np.ndarray:
    arr = np.array(value, dtype=float, copy=True).ravel()
    if arr.shape != (n,):
        raise InvalidInputError(f"Expected {name} to have shape ({n},) but got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InvalidInputError(f"{name} must be finite, got {arr}")
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, init=False)
class ExternalLoad:
    """An interaction wrench applied *to the robot* at a point.

    Attributes:
        name: label.
        point: application point [m], world frame, shape (3,).
        wrench: (f [N], tau [N·m]) about `point`, world axes, shape (6,).
    """

    name: str
    point: np.ndarray
    wrench: np.ndarray

    def __init__(self, name: str, point: npt.ArrayLike, wrench: npt.ArrayLike) -> None:
        object.__setattr__(self, "name", str(name))
        object.__setattr__(self, "point", _vec(point, "point", 3))
        object.__setattr__(self, "wrench", _vec(wrench, "wrench", 6))

    def wrench_at_origin(self) -> np.ndarray:
        """Return the load as (f, tau) about the world origin, world axes, shape (6,) (eq. 3.8)."""
        fx, fy, fz, tx, ty, tz = self.wrench.tolist()
        px, py, pz = self.point.tolist()  # tau + p x f, written out (np.cross costs ~20 us)
        return np.array((fx, fy, fz, tx + py * fz - pz * fy, ty + pz * fx - px * fz,
                         tz + px * fy - py * fx))


@dataclass(frozen=True, init=False)
class Stance:
    """Contacts, total mass, gravity and loads: what the polyhedral analysis needs.

    Attributes:
        contacts: the support contacts (each knows its pose in the world frame).
        mass: total robot mass m [kg] (plus anything it carries rigidly).
        gravity: gravity acceleration [m/s^2], world frame, shape (3,); default (0, 0, -9.81).
        loads: interaction wrenches on the robot (e.g. a carried box, a push).
    """

    contacts: tuple[Contact, ...]
    mass: float
    gravity: np.ndarray
    loads: tuple[ExternalLoad, ...] = field(default=())

    def __init__(
        self,
        contacts: Sequence[Contact],
        *,
        mass: float,
        gravity: npt.ArrayLike = (0.0, 0.0, -9.81),
        loads: Sequence[ExternalLoad] = (),
    ) -> None:
        if not mass > 0:
            raise InvalidInputError(f"mass must be > 0, got {mass}")
        names = [c.name for c in contacts]
        dupes = sorted({n for n in names if names.count(n) > 1})
        if dupes:
            raise InvalidInputError(f"contact names must be unique, got duplicates {dupes}")
        g = _vec(gravity, "gravity", 3)
        if np.linalg.norm(g[:2]) > 1e-12 or not g[2] < 0:
            raise InvalidInputError(
                f"gravity must point along -z (world z is up), got {g.tolist()}"
            )
        object.__setattr__(self, "contacts", tuple(contacts))
        object.__setattr__(self, "mass", float(mass))
        object.__setattr__(self, "gravity", g)
        object.__setattr__(self, "loads", tuple(loads))

    @property
    def weight(self) -> float:
        """Weight m |g| [N]."""
        return self.mass * float(np.linalg.norm(self.gravity))

    def load_wrench_at_origin(self) -> np.ndarray:
        """Sum of the external loads as (f, tau) about the world origin, world axes, shape (6,)."""
        total = np.zeros(6)
        for load in self.loads:
            total += load.wrench_at_origin()
        return total

    def required_contact_wrench(self, com: npt.ArrayLike) -> np.ndarray:
        """Total wrench the contacts must apply for static balance, about the world origin.

        Newton-Euler in statics: sum of contact wrenches + loads + gravity = 0, so
        w = (-m g, -c x m g) - sum(loads), with tau = r x f (thesis 3.52 with the sign fixed, A1).

        Returns:
            (f [N], tau [N·m]) about the world origin, world axes, shape (6,).
        """
        c = _vec(com, "com", 3)
        f_gravity = self.mass * self.gravity
        return np.concatenate([-f_gravity, -np.cross(c, f_gravity)]) - self.load_wrench_at_origin()

    def required_contact_wrench_affine(self) -> tuple[np.ndarray, np.ndarray]:
        """The required contact wrench as an affine function of the CoM's x-y (3.52 with A1 fixed).

        w(c) = w0 + W (c_x, c_y): with gravity along -z the CoM height does not enter.

        Returns:
            (w0 (6,), W (6, 2)): (f [N], tau [N·m]) about the world origin, world axes, and its
            derivative [N·m/m] with respect to the CoM's world x and y.
        """
        f_gravity = self.mass * self.gravity
        w0 = np.zeros(6)
        w0[:3] = -f_gravity
        if self.loads:
            w0 -= self.load_wrench_at_origin()
        gx, gy, gz = f_gravity.tolist()
        b = np.zeros((6, 2))  # columns -(e_x x m g) and -(e_y x m g) in the torque rows
        b[3:, 0] = (0.0, gz, -gy)
        b[3:, 1] = (-gz, 0.0, gx)
        return w0, b

