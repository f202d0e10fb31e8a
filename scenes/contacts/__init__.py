"""Scene contacts: one frozen dataclass per kind, each with its one ``to_contact()``.

- :class:`SceneContact`: the base (pose, friction, pyramid, force bounds, robot link);
- :class:`RectangleSceneContact`, :class:`PointSceneContact`, :class:`PolygonSceneContact`;
- :func:`contact_from_entry`: a scene file's contact entry -> its contact, defaults resolved.
"""

from scenes.contacts.contact_entry import CONTACT_KINDS, contact_from_entry
from scenes.contacts.point_scene_contact import PointSceneContact
from scenes.contacts.polygon_scene_contact import PolygonSceneContact
from scenes.contacts.rectangle_scene_contact import (
    DEFAULT_RECTANGLE_MODEL,
    RectangleModel,
    RectangleSceneContact,
)
from scenes.contacts.scene_contact import DEFAULT_PYRAMID, ContactKind, SceneContact

__all__ = [
    "CONTACT_KINDS",
    "ContactKind",
    "DEFAULT_PYRAMID",
    "DEFAULT_RECTANGLE_MODEL",
    "PointSceneContact",
    "PolygonSceneContact",
    "RectangleModel",
    "RectangleSceneContact",
    "SceneContact",
    "contact_from_entry",
]
