"""Pure scene edits: ``apply_edit(scene, edit) -> Scene | EditRejected``, no browser involved.

Every GUI control and gizmo of the app turns a user action into one of the frozen edit
dataclasses below; :func:`apply_edit` returns the edited :class:`~scenes.scene.Scene` or an
:class:`EditRejected` carrying the one-line reason (the scene layer's own message, e.g.
``"contacts[0].friction: must be >= 0, got -0.1"``). The input scene is never modified, so the
caller keeps the last valid scene when an edit is rejected.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Literal

from feasibility.contacts.friction_pyramid import PyramidSpec
from feasibility.exceptions import StancelabError
from scenes.contacts import (
    CONTACT_KINDS,
    DEFAULT_RECTANGLE_MODEL,
    PolygonSceneContact,
    RectangleSceneContact,
    SceneContact,
)
from scenes.contacts.rectangle_scene_contact import extent_of_size, size_problem
from scenes.exceptions import SceneError
from scenes.scene import Scene, SceneLoad
from web.motion_edits import AddContactEvent, with_contact_event
from web.robot_switch import switch_robot

__all__ = [
    "AddContact",
    "AddLoad",
    "ContactField",
    "Edit",
    "EditRejected",
    "MoveContact",
    "RemoveContact",
    "RemoveLoad",
    "SetCom",
    "SetContactField",
    "SetLoad",
    "SetMass",
    "SetRobot",
    "apply_edit",
    "parse_vertices",
]

ContactField = Literal["type", "size", "vertices", "friction", "pyramid_kind", "pyramid_edges",
                       "fmin", "fmax", "model", "link"]
_NUMBER_FIELDS = ("friction", "fmin")
NEW_RECTANGLE_SIZE = (0.2, 0.1)
"""Size [m] (length x, width y) given to a contact switched to, or added as, a rectangle."""
NEW_POLYGON_VERTICES = ((-0.05, -0.05), (0.05, -0.05), (0.05, 0.05), (-0.05, 0.05))
"""Vertices [m], contact frame, ccw, given to a contact switched to a polygon."""


@dataclass(frozen=True)
class EditRejected:
    """An edit the scene rules refuse; the scene it was applied to stays as it was.

    Attributes:
        message: one line naming the field and the problem.
    """

    message: str


@dataclass(frozen=True)
class MoveContact:
    """Put contact `name`'s frame at a new pose (a gizmo drag).

    Attributes:
        name: the contact.
        position: frame origin [m], world frame, shape (3,).
        quat_wxyz: frame orientation (w, x, y, z) in the world frame; normalised here.
    """

    name: str
    position: tuple[float, float, float]
    quat_wxyz: tuple[float, float, float, float]


@dataclass(frozen=True)
class SetContactField:
    """Set one property of contact `name` (units as in :class:`~scenes.contacts.SceneContact`).

    Attributes:
        name: the contact.
        field: which property; "type" also resets the geometry fields the new type needs.
        value: the new value: str for type/model/pyramid_kind/link, float [N] or dimensionless,
            int edges, (length, width) [m] for size, ((x, y), ...) [m] for vertices, None for no
            fmax.
    """

    name: str
    field: ContactField
    value: Any


@dataclass(frozen=True)
class AddContact:
    """Add a contact (a copy of an existing one's settings is the caller's choice).

    Attributes:
        contact: the new contact; its name must be new.
    """

    contact: SceneContact


@dataclass(frozen=True)
class RemoveContact:
    """Remove contact `name` (a scene keeps at least one contact)."""

    name: str


@dataclass(frozen=True)
class SetMass:
    """Set the total mass m [kg]."""

    mass: float


@dataclass(frozen=True)
class SetCom:
    """Set the CoM [m], world frame, shape (3,)."""

    com: tuple[float, float, float]


@dataclass(frozen=True)
class SetLoad:
    """Replace load `name`'s point [m] (world) and wrench (f [N], tau [N·m] about the point)."""

    name: str
    point: tuple[float, float, float]
    wrench: tuple[float, float, float, float, float, float]


@dataclass(frozen=True)
class AddLoad:
    """Add a load (its name must be new)."""

    load: SceneLoad


@dataclass(frozen=True)
class RemoveLoad:
    """Remove load `name`."""

    name: str


@dataclass(frozen=True)
class SetRobot:
    """Choose the robot: a built-in name, a model path, or None for no robot.

    Contact links are re-mapped to the new robot's frames (:func:`web.robot_switch.switch_robot`)
    or the edit is refused; the mass follows the robot unless the user set it.
    """

    robot: str | None


Edit = (AddContactEvent | MoveContact | SetContactField | AddContact | RemoveContact | SetMass
        | SetCom | SetLoad | AddLoad | RemoveLoad | SetRobot)


def parse_vertices(text: str) -> tuple[tuple[float, float], ...] | EditRejected:
    """Parse ``"x,y; x,y; ..."`` [m] (contact frame) into polygon vertices, shape (k, 2)."""
    pairs = [p.strip() for p in text.split(";") if p.strip()]
    out = []
    for pair in pairs:
        parts = [v for v in pair.replace(",", " ").split() if v]
        try:
            values = [float(v) for v in parts]
        except ValueError:
            values = []
        if len(values) != 2:
            return EditRejected(f"vertices: expected 'x, y; x, y; ...' in metres, got {pair!r}")
        out.append((values[0], values[1]))
    return tuple(out)


def _replace_contact(scene: Scene, name: str, edited: SceneContact) -> Scene:
    contacts = tuple(edited if c.name == name else c for c in scene.contacts)
    return dataclasses.replace(scene, contacts=contacts)


def _as_kind(contact: SceneContact, new_type: str) -> SceneContact:
    """`contact` rebuilt as another kind, with the geometry a new contact of that kind gets."""
    if new_type not in CONTACT_KINDS:
        raise SceneError("<edit>", "type", f"must be one of point, polygon, rectangle, got "
                         f"{new_type!r}")
    common = contact.common_fields()
    if new_type == "rectangle":
        if contact.pyramid.edges != 4:  # the default (thesis) model needs 4 edges
            common["pyramid"] = PyramidSpec(kind=contact.pyramid.kind, edges=4)
        return RectangleSceneContact.centred(size=NEW_RECTANGLE_SIZE, **common)
    if new_type == "polygon":
        return PolygonSceneContact(vertices=NEW_POLYGON_VERTICES, **common)
    return CONTACT_KINDS[new_type](**common)


def _edited_contact(contact: SceneContact, path: str, field: str, value: Any) -> SceneContact:
    """`contact` with one field set; `path` (``contacts[i]``) names it in messages."""
    if field == "type":
        return _as_kind(contact, str(value))
    if field in ("size", "vertices", "model") and field not in contact.geometry_keys:
        problem = (f"only a rectangle takes a model, this contact is a {contact.kind}"
                   if field == "model" else f"a {contact.kind} contact takes no {field}")
        raise SceneError("<edit>", f"{path}.{field}", problem)
    if field in _NUMBER_FIELDS:
        changes: dict[str, Any] = {field: float(value)}
    elif field == "fmax":
        changes = {"fmax": None if value is None else float(value)}
    elif field == "size":
        size = (float(value[0]), float(value[1]))
        problem = size_problem(size)
        if problem is not None:
            raise SceneError("<edit>", f"{path}.{problem[0]}", problem[1])
        extent_x, extent_y = extent_of_size(size)
        changes = {"extent_x": extent_x, "extent_y": extent_y}
    elif field == "vertices":
        changes = {"vertices": tuple((float(x), float(y)) for x, y in value)}
    elif field == "pyramid_kind":
        changes = {"pyramid": PyramidSpec(kind=value, edges=contact.pyramid.edges),
                   "pyramid_is_default": False}
    elif field == "pyramid_edges":
        changes = {"pyramid": PyramidSpec(kind=contact.pyramid.kind, edges=int(value)),
                   "pyramid_is_default": False}
    elif field == "model":
        changes = {"model": value or DEFAULT_RECTANGLE_MODEL}
    elif field == "link":
        changes = {"link": value or None}
    else:
        raise SceneError("<edit>", "field", f"unknown contact field {field!r}")
    return dataclasses.replace(contact, **changes)


def _index(scene: Scene, name: str) -> int:
    scene.contact(name)
    return next(i for i, c in enumerate(scene.contacts) if c.name == name)


def _apply(scene: Scene, edit: Edit) -> Scene:  # noqa: PLR0911 - one branch per edit type
    if isinstance(edit, AddContactEvent):
        return with_contact_event(scene, edit)
    if isinstance(edit, MoveContact):
        scene.contact(edit.name)
        norm = sum(v * v for v in edit.quat_wxyz) ** 0.5
        quat = tuple(float(v) / norm for v in edit.quat_wxyz) if norm > 0 else (1.0, 0, 0, 0)
        moved = dataclasses.replace(scene.contact(edit.name), rpy=None, quat_wxyz=quat,
                                    position=tuple(float(v) for v in edit.position))
        return _replace_contact(scene, edit.name, moved)
    if isinstance(edit, SetContactField):
        path = f"contacts[{_index(scene, edit.name)}]"
        edited = _edited_contact(scene.contact(edit.name), path, edit.field, edit.value)
        return _replace_contact(scene, edit.name, edited)
    if isinstance(edit, AddContact):
        return dataclasses.replace(scene, contacts=(*scene.contacts, edit.contact))
    if isinstance(edit, RemoveContact):
        scene.contact(edit.name)
        if len(scene.contacts) == 1:
            raise SceneError("<edit>", "contacts", "a scene needs at least one contact")
        kept = tuple(c for c in scene.contacts if c.name != edit.name)
        return dataclasses.replace(scene, contacts=kept)
    if isinstance(edit, SetMass):
        weight = float(edit.mass) * sum(g * g for g in scene.gravity) ** 0.5
        if weight != weight or weight in (float("inf"), float("-inf")):
            raise SceneError("<edit>", "mass", f"the weight m g of {float(edit.mass):g} kg is "
                             "not a finite number")
        return dataclasses.replace(scene, mass=float(edit.mass), mass_from_robot=False)
    if isinstance(edit, SetCom):
        return scene.with_com(edit.com)
    if isinstance(edit, SetLoad):
        loads = tuple(SceneLoad(name=ld.name, point=tuple(map(float, edit.point)),
                                wrench=tuple(map(float, edit.wrench)))
                      if ld.name == edit.name else ld for ld in scene.loads)
        if loads == scene.loads and edit.name not in {ld.name for ld in scene.loads}:
            raise SceneError("<edit>", "loads", f"no load {edit.name!r}")
        return dataclasses.replace(scene, loads=loads)
    if isinstance(edit, AddLoad):
        return dataclasses.replace(scene, loads=(*scene.loads, edit.load))
    if isinstance(edit, RemoveLoad):
        return dataclasses.replace(scene, loads=tuple(ld for ld in scene.loads
                                                      if ld.name != edit.name))
    if isinstance(edit, SetRobot):
        return switch_robot(scene, edit.robot or None)
    raise SceneError("<edit>", "", f"unknown edit {type(edit).__name__}")


def _problem(exc: SceneError) -> str:
    return f"{exc.field_path}: {exc.problem}" if exc.field_path else exc.problem


def apply_edit(scene: Scene, edit: Edit) -> Scene | EditRejected:
    """Apply one edit to a scene.

    The result is validated twice: by the scene rules (:mod:`scenes.checks`) and by building
    its feasibility stance (the contact constructors), so a scene this returns can always be
    analysed.

    Args:
        scene: the current (valid) scene; not modified.
        edit: what the user did.

    Returns:
        The edited :class:`Scene` (poses [m] in the world frame), or :class:`EditRejected` with a
        one-line message such as ``"contacts[0].fmax: must be >= fmin (10 N), got 5"``.
    """
    try:
        edited = _apply(scene, edit)
        _ = edited.stance  # built once: the live analysis uses this one
    except SceneError as exc:
        return EditRejected(_problem(exc))
    except KeyError as exc:
        return EditRejected(str(exc.args[0]) if exc.args else "unknown name")
    except StancelabError as exc:
        return EditRejected(str(exc))
    except (TypeError, ValueError) as exc:  # a value of the wrong kind from a GUI field
        return EditRejected(f"{type(edit).__name__}: {exc}")
    return edited
