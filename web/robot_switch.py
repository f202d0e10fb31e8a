"""Switching a scene's robot without breaking it: links re-mapped by name, mass following.

A contact's ``link`` names a body or site of the robot. On a switch each link is kept when
the new robot has it, else mapped to the frame with the same words (``left_foot`` ->
``l_foot_link``: side ``left``/``l`` and the part words must match, ``link`` is ignored); a
link with no such frame refuses the switch with the reason. The mass becomes the new
robot's when it came from the old robot's model (``mass_from_robot``), else it is kept.
"""

from __future__ import annotations

import dataclasses
import re

from feasibility.exceptions import InvalidInputError
from scenes.exceptions import SceneError
from scenes.robot_registry import read_robot_model, resolve_robot
from scenes.scene import Scene

__all__ = ["link_words", "map_link", "switch_robot"]

_SIDES = {"l": "left", "r": "right", "left": "left", "right": "right"}
_IGNORED = {"link", "body", "site", "frame"}


def link_words(name: str) -> frozenset[str]:
    """The words of a frame name that matter for matching (sides spelled out, 'link' dropped)."""
    words = [w for w in re.split(r"[_\W]+", name.lower()) if w]
    return frozenset(_SIDES.get(w, w) for w in words if w not in _IGNORED)


def map_link(link: str, frames: frozenset[str]) -> str | None:
    """The frame of `frames` that stands for `link`: itself, or the one unique word match."""
    if link in frames:
        return link
    words = link_words(link)
    matches = sorted(f for f in frames if link_words(f) == words)
    return matches[0] if len(matches) == 1 else None


def switch_robot(scene: Scene, robot: str | None) -> Scene:
    """`scene` with `robot` (None: no robot), links re-mapped and the mass following the robot.

    Raises:
        SceneError: the robot cannot be read, or a contact's link has no counterpart (the
            message names the contact and link).
    """
    if robot is None:
        return dataclasses.replace(scene, robot=None, mass_from_robot=False)
    try:
        info = read_robot_model(resolve_robot(robot))
    except InvalidInputError as exc:
        raise SceneError("<edit>", "robot", str(exc)) from exc
    contacts = []
    for index, contact in enumerate(scene.contacts):
        if contact.link is None:
            contacts.append(contact)
            continue
        mapped = map_link(contact.link, info.frames)
        if mapped is None:
            raise SceneError("<edit>", f"contacts[{index}].link",
                             f"{robot} has no frame for {contact.name}'s link {contact.link!r};"
                             f" clear the link or pick another robot")
        contacts.append(dataclasses.replace(contact, link=mapped))
    mass, from_robot = scene.mass, scene.mass_from_robot
    if from_robot and info.mass > 0:
        mass = info.mass
    return dataclasses.replace(scene, robot=robot, contacts=tuple(contacts), mass=mass,
                               mass_from_robot=from_robot)
