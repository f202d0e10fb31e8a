"""Scene -> feasibility :class:`~feasibility.stance.stance.Stance` (contacts with world poses).

Each scene contact becomes a :class:`~feasibility.contacts.RectangleContact`,
:class:`~feasibility.contacts.PointContact` or :class:`~feasibility.contacts.PolygonContact`
whose ``transform_contact_to_world`` maps contact coordinates to world coordinates; each load
becomes an :class:`~feasibility.stance.stance.ExternalLoad`. A constructor's
:class:`~feasibility.exceptions.InvalidInputError` comes back as a :class:`SceneError` naming the
contact or load.
"""

from __future__ import annotations

from feasibility.contacts import Contact, PointContact, PolygonContact, RectangleContact
from feasibility.exceptions import InvalidInputError
from feasibility.stance.stance import ExternalLoad, Stance
from scenes.exceptions import SceneError
from scenes.scene import DEFAULT_RECTANGLE_MODEL, Scene, SceneContact

__all__ = ["contact_from_scene", "scene_to_stance"]


def contact_from_scene(contact: SceneContact) -> Contact:
    """Build the feasibility contact of one scene contact.

    Returns:
        A contact whose wrench sets are in the contact frame (face/span) or about the world
        origin in world axes (``wrench_cone()``), per the contacts API.

    Raises:
        InvalidInputError: when the contact model rejects the values.
    """
    transform = contact.transform_contact_to_world
    common = {
        "friction": contact.friction,
        "pyramid": contact.pyramid,
        "fmin": contact.fmin,
        "fmax": contact.fmax,
    }
    if contact.type == "point":
        return PointContact(contact.name, transform, **common)
    if contact.type == "polygon":
        return PolygonContact(contact.name, transform, vertices=contact.vertices, **common)
    extent_x, extent_y = contact.rectangle_extent
    model = contact.model if contact.model is not None else DEFAULT_RECTANGLE_MODEL
    return RectangleContact(contact.name, transform, extent_x=extent_x, extent_y=extent_y,
                            model=model, **common)


def scene_to_stance(scene: Scene) -> Stance:
    """Build the stance (contacts, mass, gravity, loads) of a scene.

    Returns:
        The :class:`Stance`; its loads are (f [N], tau [N·m]) about each load's point, world axes.

    Raises:
        SceneError: naming ``scene.file`` and ``contacts[i]``/``loads[i]`` when a feasibility
            constructor rejects a value.
    """
    contacts = []
    for index, contact in enumerate(scene.contacts):
        try:
            contacts.append(contact_from_scene(contact))
        except InvalidInputError as exc:
            raise SceneError(scene.file, f"contacts[{index}]", str(exc)) from exc
    loads = []
    for index, load in enumerate(scene.loads):
        try:
            loads.append(ExternalLoad(load.name, load.point, load.wrench))
        except InvalidInputError as exc:
            raise SceneError(scene.file, f"loads[{index}]", str(exc)) from exc
    try:
        return Stance(contacts, mass=scene.mass, gravity=scene.gravity, loads=loads)
    except InvalidInputError as exc:
        raise SceneError(scene.file, "", str(exc)) from exc
