"""Which rectangles a robot's scene is analysed with (the robot's soles or the scene's).

The one step ``check``, ``report`` and the web app take before :func:`scenes.analyse`
(:func:`analyse_on_robot`), so all three agree.
"""

from __future__ import annotations

import dataclasses
import enum
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from feasibility.stance import StanceWrenchSet
    from scenes.evaluation import AnalysisOptions, SceneEvaluation
    from scenes.scene import Scene

__all__ = ["Soles", "analyse_on_robot", "robot_soles"]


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


def analyse_on_robot(scene: Scene, options: AnalysisOptions, *, soles: Soles = Soles.SCENE,
                     wrench_set: StanceWrenchSet | None = None) -> SceneEvaluation:
    """Return :func:`scenes.analyse` of `scene` with the rectangles `soles` says (world frame).

    The evaluation's ``soles`` is "robot", "scene" or None (no robot) and its ``notes`` say
    why (:func:`robot_soles`); `wrench_set` is a P(A, b) already built for the evaluated
    contacts (the web app's cache), as :func:`scenes.analyse` takes it.
    """
    from scenes.evaluation import analyse

    evaluated, used, note = robot_soles(scene, soles)
    evaluation = analyse(evaluated, options, wrench_set=wrench_set)
    notes = evaluation.notes if note is None else (*evaluation.notes, note)
    return dataclasses.replace(evaluation, notes=notes, soles=used)
