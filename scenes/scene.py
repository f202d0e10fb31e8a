"""The `Scene` domain object: what a scene file says, validated, in SI units and world frame.

A scene is plain data (tuples, strings, floats): it compares by value, hashes, and round-trips
through YAML. Its contacts are the typed family of :mod:`scenes.contacts`;
:func:`scenes.to_stance.scene_to_stance` turns it into the feasibility
:class:`~feasibility.stance.stance.Stance`. Constructing a :class:`Scene` runs the cross-field
rules of :mod:`scenes.checks` and raises :class:`~scenes.exceptions.SceneError` on the first
violation.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Literal

import numpy as np
import numpy.typing as npt

from scenes.contacts import SceneContact
from scenes.controller_block import SceneController
from scenes.ground_block import SceneGround
from scenes.motion_block import SceneMotion
from scenes.table_block import SceneTable

if TYPE_CHECKING:
    from feasibility.stance.stance import Stance

__all__ = ["DEFAULT_GRAVITY", "Scene", "SceneLoad"]

Vec3 = tuple[float, float, float]

DEFAULT_GRAVITY: Vec3 = (0.0, 0.0, -9.81)
"""Gravity acceleration [m/s^2], world frame (z up), when a scene gives none."""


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
        controller: the ``controller:`` block (validation's MCB inputs), or None.
        ground: the ``ground:`` platforms (moving or compliant) under named contacts.
        motion: the ``motion:`` block (a timeline of set points and events), or None.
        table: the ``table:`` the hands push in validation (E-ACT2), or None.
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
    controller: SceneController | None = None
    ground: tuple[SceneGround, ...] = ()
    motion: SceneMotion | None = None
    table: SceneTable | None = None
    file: str = field(default="<scene>", compare=False)

    def __post_init__(self) -> None:
        from scenes.checks import check_scene  # checks imports this module's types

        check_scene(self)

    @cached_property
    def stance(self) -> Stance:
        """The feasibility stance of this scene, built once (on first use) and then kept.

        Raises:
            SceneError: naming the contact or load a feasibility constructor rejects.
        """
        from scenes.to_stance import scene_to_stance  # to_stance imports this module

        return scene_to_stance(self)

    def with_com(self, com: npt.ArrayLike) -> Scene:
        """Return a copy with another CoM [m], world frame, shape (3,)."""
        x, y, z = (float(v) for v in np.asarray(com, dtype=float).reshape(3))
        return dataclasses.replace(self, com=(x, y, z))

    def contact(self, name: str) -> SceneContact:
        """Return the contact called `name` (KeyError listing the names when there is none)."""
        for contact in self.contacts:
            if contact.name == name:
                return contact
        raise KeyError(f"no contact {name!r}; contacts are {[c.name for c in self.contacts]}")
