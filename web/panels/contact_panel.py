"""The contact panel: edit one contact's type, size, friction, pyramid, forces, model, pose."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from scenes.contacts import PolygonSceneContact, RectangleSceneContact, SceneContact
from scenes.scene import Scene
from web.edits import (
    AddContact,
    EditRejected,
    MoveContact,
    RemoveContact,
    SetContactField,
    parse_vertices,
)
from web.gizmos import contact_quat_wxyz, gizmo_edit
from web.panels.stance_panel import SessionLike

__all__ = ["ContactPanel", "format_vertices", "new_contact_name"]

_MODELS = ("thesis", "corners")


def format_vertices(contact: SceneContact) -> str:
    """Polygon vertices as the text field shows them: ``"x, y; x, y; ..."`` [m]."""
    if not isinstance(contact, PolygonSceneContact):
        return ""
    return "; ".join(f"{x:g}, {y:g}" for x, y in contact.vertices)


def new_contact_name(scene: Scene, base: str) -> str:
    """A contact name not yet in `scene`: `base` (or "contact"), else `base_2`, `base_3`, ..."""
    names = {c.name for c in scene.contacts}
    stem = base or "contact"
    if stem not in names:
        return stem
    return next(f"{stem}_{i}" for i in range(2, 10000) if f"{stem}_{i}" not in names)


class ContactPanel:
    """Per-contact fields of one tab; every change is submitted as an edit.

    Args:
        gui: the tab's Viser GUI API.
        session: the owning session.
    """

    def __init__(self, gui: Any, session: SessionLike) -> None:
        self._session = session
        scene = session.scene
        names = tuple(c.name for c in scene.contacts)
        with gui.add_folder("Contacts"):
            self.selected = gui.add_dropdown("Contact", names, initial_value=names[0])
            self.type = gui.add_dropdown("Type", ("rectangle", "point", "polygon"))
            self.position = gui.add_vector3("Position [m]", (0.0, 0.0, 0.0), step=0.005)
            self.size = gui.add_vector2("Size [m]", (0.2, 0.1), step=0.005)
            self.vertices = gui.add_text("Vertices [m]", "")
            self.friction = gui.add_number("Friction", 0.5, step=0.05)
            self.pyramid_kind = gui.add_dropdown("Pyramid", ("inner", "outer"))
            self.pyramid_edges = gui.add_number("Pyramid edges", 4, min=3, max=64, step=1)
            self.model = gui.add_dropdown("Model", _MODELS)
            self.fmin = gui.add_number("fmin [N]", 0.0, step=1.0)
            self.fmax = gui.add_text("fmax [N]", "none")
            self.new_name = gui.add_text("New contact name", "")
            self.add = gui.add_button("Add contact")
            self.remove = gui.add_button("Remove contact")
        self._wire()
        self.refresh(scene)

    def _current(self) -> SceneContact | None:
        try:
            return self._session.scene.contact(self.selected.value)
        except KeyError:
            return None

    def _set(self, field: str, value: Any) -> None:
        contact = self._current()
        if contact is not None:
            self._session.submit(SetContactField(contact.name, field, value))  # type: ignore[arg-type]

    def _wire(self) -> None:  # noqa: PLR0915 - one small callback per field
        def user(handle: Any, fn: Any) -> None:
            handle.on_update(lambda event: fn() if event.client is not None else None)

        user(self.selected, lambda: self.refresh(self._session.scene))
        user(self.type, lambda: self._set("type", self.type.value))
        user(self.size, lambda: self._set("size", tuple(self.size.value)))
        user(self.friction, lambda: self._set("friction", self.friction.value))
        user(self.pyramid_kind, lambda: self._set("pyramid_kind", self.pyramid_kind.value))
        user(self.pyramid_edges, lambda: self._set("pyramid_edges", int(self.pyramid_edges.value)))
        user(self.model, lambda: self._set("model", self.model.value))
        user(self.fmin, lambda: self._set("fmin", self.fmin.value))
        user(self.fmax, self._fmax_edited)
        user(self.vertices, self._vertices_edited)
        user(self.position, self._position_edited)

        @self.add.on_click
        def _(_: Any) -> None:
            contact = self._current() or self._session.scene.contacts[0]
            name = new_contact_name(self._session.scene, self.new_name.value.strip())
            x, y, z = contact.position
            added = dataclasses.replace(contact, name=name, position=(x + 0.1, y, z), link=None)
            if self._session.submit(AddContact(added)):
                self.selected.value = name
                self.refresh(self._session.scene)

        @self.remove.on_click
        def _(_: Any) -> None:
            contact = self._current()
            if contact is not None:
                self._session.submit(RemoveContact(contact.name))

    def _fmax_edited(self) -> None:
        text = self.fmax.value.strip().lower()
        if text in ("", "none", "inf"):
            self._set("fmax", None)
            return
        try:
            self._set("fmax", float(text))
        except ValueError:
            self._session.notify(f"fmax: expected a number [N] or 'none', got {text!r}",
                                 error=True)

    def _vertices_edited(self) -> None:
        parsed = parse_vertices(self.vertices.value)
        if isinstance(parsed, EditRejected):
            self._session.notify(parsed.message, error=True)
        else:
            self._set("vertices", parsed)

    def _position_edited(self) -> None:
        contact = self._current()
        if contact is None:
            return
        edit = gizmo_edit(contact.name, np.array(self.position.value), contact_quat_wxyz(contact))
        self._session.submit(MoveContact(edit.name, edit.position, edit.quat_wxyz))

    def refresh(self, scene: Scene) -> None:
        """Show the selected contact of `scene` (programmatic: no edit is submitted)."""
        names = tuple(c.name for c in scene.contacts)
        if tuple(self.selected.options) != names:
            self.selected.options = names
        if self.selected.value not in names:
            self.selected.value = names[0]
        contact = scene.contact(self.selected.value)
        self.type.value = contact.kind
        self.position.value = tuple(float(v) for v in contact.position)
        self.size.visible = "size" in contact.geometry_keys
        self.model.visible = contact.model_name() is not None
        self.vertices.visible = "vertices" in contact.geometry_keys
        if isinstance(contact, RectangleSceneContact):
            self.size.value = contact.size
        if contact.model_name() is not None:
            self.model.value = contact.model_name()
        self.vertices.value = format_vertices(contact)
        self.friction.value = float(contact.friction)
        self.pyramid_kind.value = contact.pyramid.kind
        self.pyramid_edges.value = int(contact.pyramid.edges)
        self.fmin.value = float(contact.fmin)
        self.fmax.value = "none" if contact.fmax is None else f"{contact.fmax:g}"
