"""A scene file's contact entry -> its :class:`SceneContact`, every default resolved here, once.

The entry is the pydantic :class:`~scenes.schema.ContactModel`; its ``type`` picks the class.
The rules only a file can break (a key the kind does not take, both ``size`` and ``extent``, a
rectangle without either) are checked here and raised as a
:class:`~scenes.exceptions.SceneError` naming the file and the field path.
"""

from __future__ import annotations

from typing import Any

from feasibility.contacts.friction_pyramid import PyramidSpec
from scenes.contacts.point_scene_contact import PointSceneContact
from scenes.contacts.polygon_scene_contact import PolygonSceneContact
from scenes.contacts.rectangle_scene_contact import (
    DEFAULT_RECTANGLE_MODEL,
    RectangleSceneContact,
    extent_of_size,
    size_problem,
)
from scenes.contacts.scene_contact import DEFAULT_PYRAMID, SceneContact
from scenes.exceptions import SceneError
from scenes.schema import ContactModel

__all__ = ["CONTACT_KINDS", "contact_from_entry"]

CONTACT_KINDS: dict[str, type[SceneContact]] = {
    cls.kind: cls for cls in (RectangleSceneContact, PointSceneContact, PolygonSceneContact)
}
"""The scene-contact class of each file ``type``."""


def _floats(values: Any) -> Any:
    return None if values is None else tuple(float(v) for v in values)


def contact_from_entry(entry: ContactModel, *, file: str, path: str) -> SceneContact:
    """Build the scene contact of one validated file entry.

    Args:
        entry: the entry, already type- and range-checked by the schema.
        file: the scene file (for messages).
        path: the entry's field path, e.g. ``contacts[2]``.

    Raises:
        SceneError: a geometry key the kind does not take, or missing or contradicting ones.
    """
    cls = CONTACT_KINDS[entry.type]
    given = {"size": entry.size is not None, "extent": entry.extent is not None,
             "vertices": entry.vertices is not None, "model": entry.model is not None}
    for key, present in given.items():
        if present and key not in cls.geometry_keys:
            problem = (f"only a rectangle takes a model, this contact is a {entry.type}"
                       if key == "model" else f"a {entry.type} contact takes no {key}")
            raise SceneError(file, f"{path}.{key}", problem)
    common = {
        "name": entry.name,
        "link": entry.link,
        "position": _floats(entry.position),
        "quat_wxyz": _floats(entry.orientation),
        "rpy": _floats(entry.rpy),
        "friction": entry.friction,
        "pyramid": (DEFAULT_PYRAMID if entry.pyramid is None
                    else PyramidSpec(kind=entry.pyramid.kind, edges=entry.pyramid.edges)),
        "pyramid_is_default": entry.pyramid is None,
        "fmin": entry.fmin,
        "fmax": entry.fmax,
    }
    if cls is RectangleSceneContact:
        return _rectangle(entry, common, file=file, path=path)
    if cls is PolygonSceneContact:
        if entry.vertices is None:
            raise SceneError(file, path, "a polygon needs vertices: [[x, y], ...] in the "
                             "contact frame")
        return PolygonSceneContact(vertices=tuple(_floats(v) for v in entry.vertices), **common)
    return cls(**common)


def _rectangle(entry: ContactModel, common: dict[str, Any], *, file: str, path: str
               ) -> RectangleSceneContact:
    model = entry.model if entry.model is not None else DEFAULT_RECTANGLE_MODEL
    if entry.size is not None and entry.extent is not None:
        raise SceneError(file, f"{path}.extent", "give either size or extent, not both")
    if entry.size is not None:
        problem = size_problem(entry.size)
        if problem is not None:
            raise SceneError(file, f"{path}.{problem[0]}", problem[1])
        extent_x, extent_y = extent_of_size(entry.size)
    elif entry.extent is not None:
        extent_x, extent_y = _floats(entry.extent.x), _floats(entry.extent.y)
    else:
        raise SceneError(file, path, "a rectangle needs size: [length, width] or extent: "
                         "{x: [..], y: [..]}")
    return RectangleSceneContact(extent_x=extent_x, extent_y=extent_y, model=model, **common)
