"""Pydantic models of a scene file: structure, types, per-field ranges; source of the JSON Schema.

Cross-field rules (unit quaternions, fmin <= fmax, convex counter-clockwise polygons, unique names)
live in :mod:`scenes.checks`, where they also guard scenes built in code. Every model forbids
unknown keys. Units are SI and given in each field's description; positions and directions are
in the world frame (z up) unless a field says "contact frame".
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, StrictFloat, StrictInt, StrictStr

from scenes.controller_block import ControllerModel
from scenes.ground_block import GroundModel
from scenes.motion_block import MotionModel
from scenes.schema_types import Name, Vec2, Vec3, Vec4, Vec6, _Model
from scenes.table_block import TableModel

__all__ = [
    "ContactModel",
    "ExtentModel",
    "LoadModel",
    "PyramidModel",
    "SceneModel",
]

__all__ += ["Name", "Vec2", "Vec3", "Vec4", "Vec6"]


class PyramidModel(_Model):
    """The linear friction pyramid that approximates the Coulomb cone (thesis (3.37), Fig. 3.6)."""

    kind: Literal["inner", "outer"] = Field(
        description="inner: inscribed in the Coulomb cone (conservative; with 4 edges |f_x|, "
        "|f_y| <= mu/sqrt(2) f_z as in the thesis); outer: circumscribed (|f_x|, |f_y| <= mu f_z).",
    )
    edges: StrictInt = Field(ge=3, description="Number of pyramid edges (>= 3); 4 is the thesis's.")


class ExtentModel(_Model):
    """A rectangle given by its bounds in the contact frame (the origin need not be the centre)."""

    x: Vec2 = Field(description="[x_min, x_max] [m] along the contact x axis (the long side).")
    y: Vec2 = Field(description="[y_min, y_max] [m] along the contact y axis.")


class ContactModel(_Model):
    """One support contact: a flat rectangle, a polygon or a single point (thesis 3.4)."""

    name: Name = Field(description="Unique contact name, e.g. left_foot. Without a link, "
                       "validate puts the contact on the robot's contact frame of this name "
                       "(e.g. left_shin, left_knee, left_thigh, left_forearm, right_toe).")
    link: Name | None = Field(
        default=None, description="Robot body or site the contact belongs to (optional)."
    )
    type: Literal["rectangle", "point", "polygon"] = Field(
        description="rectangle (11-row model (3.42) or corner model), point (3.43-3.44, with a "
        "friction pyramid when friction > 0) or polygon (a pyramid at each vertex).",
    )
    position: Vec3 = Field(description="Contact frame origin [m], world frame.")
    orientation: Vec4 | None = Field(
        default=None,
        description="Unit quaternion (w, x, y, z) of the contact frame in the world; its z axis "
        "is the surface normal pointing into the robot. Give this or rpy; neither means identity "
        "(a flat contact with normal +z).",
    )
    rpy: Vec3 | None = Field(
        default=None,
        description="Roll, pitch, yaw [rad] of the contact frame, R = Rz(yaw) Ry(pitch) Rx(roll).",
    )
    size: Vec2 | None = Field(
        default=None,
        description="Rectangle [length along x, width along y] [m], centred on the frame origin.",
    )
    extent: ExtentModel | None = Field(
        default=None, description="Rectangle bounds [m] in the contact frame (instead of size)."
    )
    vertices: list[Vec2] | None = Field(
        default=None,
        description="Polygon vertices [[x, y], ...] [m] in the contact frame, convex and "
        "counter-clockwise seen from the normal.",
    )
    friction: StrictFloat = Field(  # >= 0 is checked by SceneContact.problems, the one place
        json_schema_extra={"minimum": 0.0},
        description="Coulomb friction coefficient mu (>= 0); 0 on a point contact means "
        "normal force only (3.44).",
    )
    pyramid: PyramidModel | None = Field(
        default=None,
        description="Friction pyramid; when left out the documented default (inner, 4 edges) "
        "is used and reported as such.",
    )
    model: Literal["thesis", "corners"] | None = Field(
        default=None,
        description="Rectangle model: thesis (two-edge rotational friction, (3.42); the default) "
        "or corners (a pyramid at each corner, Caron et al. 2015).",
    )
    fmin: StrictFloat = Field(
        default=0.0, ge=0.0, description="Minimum normal force f_min [N] (3.27), >= 0."
    )
    fmax: StrictFloat | None = Field(
        default=None, gt=0.0, description="Maximum normal force f_max [N], or null for none."
    )


class LoadModel(_Model):
    """An interaction wrench applied to the robot (a carried box, a push), world frame."""

    name: Name = Field(description="Unique load name.")
    point: Vec3 = Field(description="Application point [m], world frame.")
    wrench: Vec6 = Field(
        description="(f_x, f_y, f_z [N], tau_x, tau_y, tau_z [N·m]) on the robot, about `point`, "
        "world axes.",
    )
    link: Name | None = Field(
        default=None,
        description="Robot contact frame, body or site the load acts on in validation (checked "
        "there against the robot profile); default: the body nearest `point` in the posture.",
    )


class SceneModel(_Model):
    """A stance to evaluate: contacts, the robot's mass and CoM, gravity and external loads."""

    name: Name = Field(description="Scene name.")
    description: StrictStr | None = Field(default=None, description="One-line description.")
    source: StrictStr | None = Field(
        default=None, description="Where the scene comes from (thesis section, paper)."
    )
    robot: Name | None = Field(
        default=None,
        description="A built-in robot name (see `stancelab scenes --robots`) or a path to an "
        "MJCF (.xml) or URDF (.urdf) file, relative to the scene file.",
    )
    mass: StrictFloat | None = Field(
        default=None, gt=0.0,
        description="Total mass m [kg]; optional when a robot is given (then the model's mass).",
    )
    com: Vec3 | None = Field(default=None, description="CoM position to evaluate [m], world frame.")
    gravity: Vec3 | None = Field(
        default=None,
        description="Gravity acceleration [m/s^2], world frame, along -z; default (0, 0, -9.81).",
    )
    expect: Literal["feasible", "infeasible"] | None = Field(
        default=None, description="The verdict the author expects at `com` (for regression runs)."
    )
    contacts: Annotated[list[ContactModel], Field(min_length=1)] = Field(
        description="The support contacts (at least one)."
    )
    loads: list[LoadModel] = Field(
        default_factory=list, description="Interaction wrenches on the robot, world frame."
    )
    controller: ControllerModel | None = Field(
        default=None, description="The stance's inputs to the balancing controller in "
        "validation (weights, default wrenches, gains, interaction tasks; thesis Table 6.2).",
    )
    ground: list[GroundModel] = Field(
        default_factory=list, description="Moving or compliant platforms under named contacts "
        "in validation (MCB-PC, thesis 6.4).",
    )
    motion: MotionModel | None = Field(
        default=None, description="A timeline: CoM, base and end-effector set points over time, "
        "contact make/break events (thesis 6.7.3), load events and pushes.",
    )
    table: TableModel | None = Field(
        default=None, description="A heavy table on the floor that named loads' hands push "
        "along +x in validation (a sliding body; MCB-ACT's table push, thesis 6.5).",
    )
