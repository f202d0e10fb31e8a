"""The `Scene` domain object: what a scene file says, validated, in SI units and world frame.

A scene is plain data (tuples, strings, floats): it compares by value, hashes, and round-trips
through YAML. :func:`scenes.to_stance.scene_to_stance` turns it into the feasibility
:class:`~feasibility.stance.stance.Stance`. Constructing a :class:`Scene` runs the cross-field
rules of :mod:`scenes.checks` and raises :class:`~scenes.exceptions.SceneError` on the first
violation.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt

from feasibility.contacts.friction_pyramid import PyramidSpec
from feasibility.spatial import Transform, quat_wxyz_to_matrix, rpy_to_matrix

__all__ = [
    "DEFAULT_GRAVITY",
    "DEFAULT_PYRAMID",
    "DEFAULT_RECTANGLE_MODEL",
    "ContactType",
    "RectangleModel",
    "Scene",
    "SceneContact",
    "SceneLoad",
]

ContactType = Literal["rectangle", "point", "polygon"]
RectangleModel = Literal["thesis", "corners"]
Vec3 = tuple[float, float, float]

DEFAULT_PYRAMID = PyramidSpec(kind="inner", edges=4)
"""The friction pyramid of a contact whose scene entry has no ``pyramid`` (the only place this
default is set): inscribed in the Coulomb cone, 4 edges, i.e. mu~ = mu / sqrt(2) as in (3.37)."""

DEFAULT_RECTANGLE_MODEL: RectangleModel = "thesis"
"""The rectangle model when a scene gives none: the thesis's two-edge rotational friction (3.42)."""

DEFAULT_GRAVITY: Vec3 = (0.0, 0.0, -9.81)
"""Gravity acceleration [m/s^2], world frame (z up), when a scene gives none."""


AXIS_SNAP = 1e-7
"""Rotation-matrix entries this close to 0, 1 or -1 are snapped to it when a scene is read."""


def snap_rotation(rotation: np.ndarray) -> np.ndarray:
    """Snap near-axis-aligned entries of a rotation matrix, then re-orthonormalise (polar SVD)."""
    r = np.asarray(rotation, dtype=float).copy()
    for target in (0.0, 1.0, -1.0):
        r[np.abs(r - target) <= AXIS_SNAP] = target
    u, _, vt = np.linalg.svd(r)
    return u @ vt


@dataclass(frozen=True, kw_only=True)
class SceneContact:
    """One support contact of a scene.

    Attributes:
        name: unique name within the scene.
        type: "rectangle", "point" or "polygon".
        position: contact-frame origin [m], world frame.
        quat_wxyz: orientation as a unit quaternion (w, x, y, z), or None when `rpy` is given.
        rpy: orientation as roll, pitch, yaw [rad] (R = Rz(y) Ry(p) Rx(r)), or None.
        friction: Coulomb coefficient mu (dimensionless, >= 0).
        pyramid: the friction pyramid.
        pyramid_is_default: True when the file gave no pyramid and :data:`DEFAULT_PYRAMID` is used.
        model: rectangle model ("thesis" or "corners"); None for points and polygons.
        size: rectangle (length along x, width along y) [m], centred; or None.
        extent_x: rectangle (x_min, x_max) [m] in the contact frame; or None.
        extent_y: rectangle (y_min, y_max) [m] in the contact frame; or None.
        vertices: polygon vertices ((x, y), ...) [m], contact frame, ccw; or None.
        fmin: minimum normal force [N].
        fmax: maximum normal force [N], or None.
        link: robot body or site the contact belongs to, or None.
    """

    name: str
    type: ContactType
    position: Vec3
    quat_wxyz: tuple[float, float, float, float] | None = None
    rpy: Vec3 | None = None
    friction: float
    pyramid: PyramidSpec = DEFAULT_PYRAMID
    pyramid_is_default: bool = field(default=False, compare=False)
    model: RectangleModel | None = None
    size: tuple[float, float] | None = None
    extent_x: tuple[float, float] | None = None
    extent_y: tuple[float, float] | None = None
    vertices: tuple[tuple[float, float], ...] | None = None
    fmin: float = 0.0
    fmax: float | None = None
    link: str | None = None

    @property
    def transform_contact_to_world(self) -> Transform:
        """Pose of the contact frame: p_world = R p_contact + position.

        The quaternion is normalised, and rotation entries within ``AXIS_SNAP`` of 0 or ±1 are
        snapped (then re-orthonormalised): a typed right angle such as ``1.5707963`` means pi/2,
        and the 3e-8 it is off would otherwise make the polyhedra nearly degenerate.
        """
        if self.rpy is not None:
            rotation = rpy_to_matrix(self.rpy)
        else:
            quat = np.array(self.quat_wxyz if self.quat_wxyz is not None else (1, 0, 0, 0.0))
            rotation = quat_wxyz_to_matrix(quat / np.linalg.norm(quat))
        return Transform(snap_rotation(rotation), self.position)

    @property
    def rectangle_extent(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """Rectangle ((x_min, x_max), (y_min, y_max)) [m] in the contact frame (size or extent)."""
        if self.size is not None:
            half_x, half_y = 0.5 * self.size[0], 0.5 * self.size[1]
            return (-half_x, half_x), (-half_y, half_y)
        if self.extent_x is None or self.extent_y is None:
            raise AttributeError(f"contact {self.name!r} is a {self.type}, not a rectangle")
        return self.extent_x, self.extent_y

    def outline_in_contact_frame(self) -> np.ndarray:
        """Counter-clockwise outline [m] in the contact frame, shape (k, 2); (1, 2) for a point."""
        if self.type == "point":
            return np.zeros((1, 2))
        if self.type == "polygon":
            return np.array(self.vertices, dtype=float)
        (x0, x1), (y0, y1) = self.rectangle_extent
        return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=float)

    def outline_world(self) -> np.ndarray:
        """The outline's points [m] in the world frame, shape (k, 3) (contact-frame z = 0)."""
        local = self.outline_in_contact_frame()
        points = np.column_stack([local, np.zeros(local.shape[0])])
        return self.transform_contact_to_world.apply(points).reshape(-1, 3)


@dataclass(frozen=True, kw_only=True)
class SceneLoad:
    """An interaction wrench applied to the robot.

    Attributes:
        name: unique name within the scene.
        point: application point [m], world frame.
        wrench: (f [N], tau [N·m]) on the robot about `point`, world axes.
        link: the robot frame or body it acts on in simulation, or None (the body nearest
            `point`).
    """

    name: str
    point: Vec3
    wrench: tuple[float, float, float, float, float, float]
    link: str | None = None


@dataclass(frozen=True, kw_only=True)
class Scene:
    """A validated scene (see docs/scene-format.md).

    Attributes:
        name: scene name.
        contacts: the support contacts (at least one).
        mass: total mass m [kg] (the robot model's when `mass_from_robot`).
        mass_from_robot: True when the file gave no mass and it was summed from the robot model.
        com: CoM to evaluate [m], world frame, or None.
        gravity: gravity acceleration [m/s^2], world frame, along -z.
        loads: interaction wrenches on the robot.
        robot: built-in robot name or model path as written in the file, or None.
        description: one-line description, or None.
        source: provenance (thesis section, paper), or None.
        expect: the verdict the author expects at `com` ("feasible"/"infeasible"), or None.
        file: where the scene was read from (for messages; not part of equality).

    Raises:
        SceneError: on construction, for the first cross-field rule the scene breaks.
    """

    name: str
    contacts: tuple[SceneContact, ...]
    mass: float
    mass_from_robot: bool = False
    com: Vec3 | None = None
    gravity: Vec3 = DEFAULT_GRAVITY
    loads: tuple[SceneLoad, ...] = ()
    robot: str | None = None
    description: str | None = None
    source: str | None = None
    expect: Literal["feasible", "infeasible"] | None = None
    file: str = field(default="<scene>", compare=False)

    def __post_init__(self) -> None:
        from scenes.checks import check_scene  # checks imports this module's types

        check_scene(self)

    def with_com(self, com: npt.ArrayLike) -> Scene:
        """Return a copy with another CoM [m], world frame, shape (3,)."""
        values = np.asarray(com, dtype=float).ravel()
        return dataclasses.replace(self, com=tuple(float(v) for v in values))

    def contact(self, name: str) -> SceneContact:
        """Return the contact called `name` (KeyError listing the names when there is none)."""
        for contact in self.contacts:
            if contact.name == name:
                return contact
        raise KeyError(f"no contact {name!r}; contacts are {[c.name for c in self.contacts]}")
