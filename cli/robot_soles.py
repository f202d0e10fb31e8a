"""Which rectangles ``check`` (and ``report``'s check record) evaluates on a robot's scene."""

from __future__ import annotations

import enum
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from scenes.scene import Scene

__all__ = ["Soles", "robot_soles"]


class Soles(enum.StrEnum):
    """Which rectangles `check` evaluates on a scene that names a robot."""

    SCENE = "scene"
    ROBOT = "robot"


def robot_soles(scene: Scene, soles: Soles) -> tuple[Scene, str | None, str | None]:
    """Return (the scene to evaluate, "robot" | "scene" | None, a note or None).

    With ``robot`` soles, each rectangle on a sole of a robot with a profile is clipped to the
    sole (what ``validate`` simulates); with ``scene`` soles the rectangles stay as written and
    the note says where the robot's soles differ. A scene without a robot: (scene, None, None).
    """
    if scene.robot is None:
        return scene, None, None
    from balance.exceptions import RobotModelError
    from balance.robots.soles import robot_scene

    try:
        clipped = robot_scene(scene)
    except RobotModelError as exc:
        return scene, "scene", (f"evaluated the scene's rectangles, not robot {scene.robot}'s "
                                f"soles: {exc}")
    changed = [c.name for c, d in zip(scene.contacts, clipped.contacts, strict=True) if c != d]
    if not changed:
        return scene, "robot", f"the scene's rectangles lie within robot {scene.robot}'s soles"
    names = ", ".join(changed)
    if soles is Soles.ROBOT:
        return clipped, "robot", f"evaluated with robot {scene.robot}'s soles: {names} clipped"
    return scene, "scene", (f"evaluated the scene's rectangles: {names} extend beyond robot "
                            f"{scene.robot}'s soles (validate clips them; --soles robot "
                            "evaluates that)")
