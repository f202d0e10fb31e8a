"""Scene -> feasibility :class:`~feasibility.stance.stance.Stance` (contacts with world poses).

Each scene contact becomes its feasibility contact through its own
:meth:`~scenes.contacts.SceneContact.to_contact`; each load
becomes an :class:`~feasibility.stance.stance.ExternalLoad`. A constructor's
:class:`~feasibility.exceptions.InvalidInputError` comes back as a :class:`SceneError` naming the
contact or load.
"""

from __future__ import annotations

from feasibility.exceptions import InvalidInputError
from feasibility.stance.stance import ExternalLoad, Stance
from scenes.exceptions import SceneError
from scenes.scene import Scene

__all__ = ["scene_to_stance"]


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
            contacts.append(contact.to_contact())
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
