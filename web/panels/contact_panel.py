"""The contact panel: edit one contact's type, size, friction, pyramid, forces, model, pose."""

from __future__ import annotations

import dataclasses
from typing import Any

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
from web.gizmos import contact_quat_wxyz
from web.number_fields import NumberField, format_number, parse_number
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
        notify = session.notify
        with gui.add_folder("Contacts"):
            self.selected = gui.add_dropdown("Contact", names, initial_value=names[0],
                                             hint="The contact the fields below edit")
            self.type = gui.add_dropdown("Type", ("rectangle", "point", "polygon"),
                                         hint="Contact shape: rectangle (size), point, or "
                                              "polygon (vertices)")
            self.position = NumberField(
                gui, "Position [m]", (0.0, 0.0, 0.0), notify=notify,
                hint="Contact frame origin x, y, z [m], world frame (or drag the gizmo)",
                on_value=self._position_edited)
            self.size = NumberField(
                gui, "Size [m]", (0.2, 0.1), notify=notify,
                hint="Rectangle length (contact x) and width (contact y) [m]",
                on_value=lambda v: self._set("size", v))
            self.vertices = gui.add_text("Vertices [m]", "",
                                         hint="Polygon vertices 'x, y; x, y; ...' [m], contact "
                                              "frame, counter-clockwise")
            self.friction = NumberField(
                gui, "Friction", (0.5,), notify=notify, what="friction",
                hint="Static friction coefficient mu (dimensionless, >= 0)",
                on_value=lambda v: self._set("friction", v))
            self.pyramid_kind = gui.add_dropdown(
                "Pyramid", ("inner", "outer"),
                hint="Friction pyramid: inner (inscribed in the cone, conservative) or outer")
            self.pyramid_edges = NumberField(
                gui, "Pyramid edges", (4,), notify=notify, what="pyramid edges",
                hint="Number of pyramid edges (an integer >= 3)",
                on_value=self._edges_edited)
            self.model = gui.add_dropdown("Model", _MODELS,
                                          hint="Rectangle contact model: thesis (CWC, 3.23) "
                                               "or corners (a point contact per corner)")
            self.fmin = NumberField(
                gui, "fmin [N]", (0.0,), notify=notify, what="fmin",
                hint="Minimum normal force [N] (>= 0)", on_value=lambda v: self._set("fmin", v))
            self.fmax = gui.add_text("fmax [N]", "none",
                                     hint="Maximum normal force [N], or 'none' for no limit")
            self.new_name = gui.add_text("New contact name", "",
                                         hint="Name of the contact 'Add contact' creates")
            self.add = gui.add_button("Add contact",
                                      hint="Copy the chosen contact 10 cm along world x")
            self.remove = gui.add_button("Remove contact",
                                         hint="Remove the chosen contact (asks; Undo restores)")
            self.confirm_remove = gui.add_button("Confirm remove", visible=False,
                                                 color="red",
                                                 hint="Click to remove the contact for good "
                                                      "(Undo still restores it)")
        self._wire()
        self.refresh(scene)

    def _current(self) -> SceneContact | None:
        try:
            return self._session.scene.contact(self.selected.value)
        except KeyError:
            return None

    def _set(self, field: str, value: Any) -> bool:
        contact = self._current()
        if contact is None:
            return False
        return self._session.submit(SetContactField(contact.name, field, value))  # type: ignore[arg-type]

    def _edges_edited(self, value: float) -> bool:
        if value != int(value):
            self._session.notify(f"pyramid edges: expected an integer, got {value:g}",
                                 error=True)
            return False
        return self._set("pyramid_edges", int(value))

    def _wire(self) -> None:
        def user(handle: Any, fn: Any) -> None:
            handle.on_update(lambda event: fn() if event.client is not None else None)

        user(self.selected, lambda: self.refresh(self._session.scene))
        user(self.type, lambda: self._set("type", self.type.value))
        user(self.pyramid_kind, lambda: self._set("pyramid_kind", self.pyramid_kind.value))
        user(self.model, lambda: self._set("model", self.model.value))
        user(self.fmax, self._fmax_edited)
        user(self.vertices, self._vertices_edited)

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
                self.confirm_remove.label = f"Confirm: remove {contact.name}"
                self.confirm_remove.visible = True

        @self.confirm_remove.on_click
        def _(_: Any) -> None:
            self.confirm_remove.visible = False
            contact = self._current()
            if contact is not None and self._session.submit(RemoveContact(contact.name)):
                self._session.notify(f"removed {contact.name} (Undo restores it)", error=False)

    def _fmax_edited(self) -> None:
        text = self.fmax.value.strip().lower()
        if text in ("", "none", "inf"):
            self._set("fmax", None)
            return
        value = parse_number(text, "fmax")
        if isinstance(value, str):
            self._session.notify(f"{value} (a number [N] or 'none')", error=True)
            self.refresh(self._session.scene)
            return
        self._set("fmax", value)

    def _vertices_edited(self) -> None:
        parsed = parse_vertices(self.vertices.value)
        if isinstance(parsed, EditRejected):
            self._session.notify(parsed.message, error=True)
        else:
            self._set("vertices", parsed)

    def _position_edited(self, position: tuple[float, float, float]) -> bool:
        contact = self._current()
        if contact is None:
            return False
        quat = contact.quat_wxyz if contact.quat_wxyz is not None else tuple(
            float(v) for v in contact_quat_wxyz(contact))
        return self._session.submit(MoveContact(contact.name, position, quat))  # type: ignore[arg-type]

    def refresh(self, scene: Scene) -> None:
        """Show the selected contact of `scene` (programmatic: no edit is submitted)."""
        names = tuple(c.name for c in scene.contacts)
        if tuple(self.selected.options) != names:
            self.selected.options = names
        if self.selected.value not in names:
            self.selected.value = names[0]
        contact = scene.contact(self.selected.value)
        self.type.value = contact.kind
        self.position.show(contact.position)
        self.confirm_remove.visible = False
        self.size.visible = "size" in contact.geometry_keys
        self.model.visible = contact.model_name() is not None
        self.vertices.visible = "vertices" in contact.geometry_keys
        if isinstance(contact, RectangleSceneContact):
            self.size.show(contact.size)
        if contact.model_name() is not None:
            self.model.value = contact.model_name()
        self.vertices.value = format_vertices(contact)
        self.friction.show((contact.friction,))
        self.pyramid_kind.value = contact.pyramid.kind
        self.pyramid_edges.show((contact.pyramid.edges,))
        self.fmin.show((contact.fmin,))
        self.fmax.value = "none" if contact.fmax is None else format_number(contact.fmax)
