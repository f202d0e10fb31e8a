"""The robot's soles under a scene's rectangle contacts: the contact the real foot can make.

A scene's rectangle on a robot's sole frame is intersected with the sole's collision extent (the
foot cannot push beyond it); ``check`` and ``validate`` both evaluate these contacts.
"""

from __future__ import annotations

import dataclasses

from balance.robots import resolve_profile
from balance.robots.profile import ContactFrame, RobotProfile
from scenes.contacts import RectangleSceneContact, SceneContact
from scenes.scene import Scene

__all__ = ["DEFAULT_ROBOT", "clip_to_robot_sole", "contact_frame_name", "robot_scene",
           "scene_on_soles", "sole_frame"]

DEFAULT_ROBOT = "g1"
"""The robot a scene without ``robot`` is validated on."""


def contact_frame_name(contact: SceneContact) -> str:
    """Return the robot frame a scene contact is on: its ``link``, else its name."""
    return contact.link if contact.link is not None else contact.name


def sole_frame(contact: SceneContact, profile: RobotProfile) -> ContactFrame | None:
    """The robot's rectangle frame under a rectangle scene contact, or None."""
    frame = profile.frame(contact_frame_name(contact))
    if (not isinstance(contact, RectangleSceneContact) or frame.kind != "rectangle"
            or frame.extent_x is None):
        return None
    return frame


def clip_to_robot_sole(contact: SceneContact, profile: RobotProfile) -> SceneContact:
    """Return the scene contact intersected with the robot sole it is on.

    Only a rectangle on a rectangle frame changes; other contacts are returned as they are.
    The real foot cannot push beyond its collision geometry, so this is the contact the robot
    makes; the support polygon of these contacts is the one simulation can be held to.
    """
    frame = sole_frame(contact, profile)
    if frame is None:
        return contact
    (x0, x1), (y0, y1) = contact.rectangle_extent
    ex = (max(x0, frame.extent_x[0]), min(x1, frame.extent_x[1]))
    ey = (max(y0, frame.extent_y[0]), min(y1, frame.extent_y[1]))
    if (ex, ey) == ((x0, x1), (y0, y1)):
        return contact
    return contact.with_extent(ex, ey)


def robot_scene(scene: Scene, robot: str | None = None) -> Scene:
    """Return `scene` with every sole rectangle clipped to the robot's (:func:`clip_to_robot_sole`).

    `robot` is a robot name or profile file (default: the scene's, else g1).
    """
    return scene_on_soles(scene, resolve_profile(robot or scene.robot or DEFAULT_ROBOT))


def scene_on_soles(scene: Scene, profile: RobotProfile) -> Scene:
    """Return `scene` with every sole rectangle clipped to `profile`'s soles."""
    return dataclasses.replace(scene, contacts=tuple(clip_to_robot_sole(c, profile)
                                                     for c in scene.contacts))
