"""HMCB task names and the hierarchies of thesis Table 7.2 (tasks of Table 7.3).

A hierarchy is a tuple of levels, each a tuple of task names, the highest priority first:
``support`` (J_sup, -F_sup), ``com`` (J_c = [I_6 0], F_c^cpl (6.1)), ``interaction`` (every
interaction frame, J_int, F_int^cpl (6.3)) and ``posture`` (J_pose = [0 I_n], tau_pose (6.33)).
The support task must be at level 1 (7.2: no other task may change the resultant support
wrench) and the CoM task must be present.
"""

from __future__ import annotations

from collections.abc import Sequence

from feasibility.exceptions import InvalidInputError
from scenes.controller_block import HMCB_TASKS, levels_problems

__all__ = ["DEFAULT_HIERARCHY", "HIERARCHIES", "TASKS", "Levels", "check_levels",
           "resolve_hierarchy"]

Levels = tuple[tuple[str, ...], ...]

TASKS = HMCB_TASKS

HIERARCHIES: dict[str, Levels] = {
    "com-over-int": (("support",), ("com",), ("interaction",), ("posture",)),
    "int-over-com": (("support",), ("interaction",), ("com",), ("posture",)),
    "confined": (("support",), ("com", "interaction"), ("posture",)),
    "mcb-equivalent": (("support", "com", "interaction"), ("posture",)),
}
"""Table 7.2: "CoM over Int", "Int over CoM", "Confined spaces", "MCB equivalent"."""

DEFAULT_HIERARCHY = "confined"


def check_levels(levels: Sequence[Sequence[str]], where: str = "levels") -> Levels:
    """Return `levels` as a tuple of tuples, or raise one line naming what is wrong.

    Raises:
        InvalidInputError: an unknown or repeated task, an empty level, support not at level
            1, or no com task (:func:`scenes.controller_block.levels_problems`).
    """
    for path, problem in levels_problems(levels, where):
        raise InvalidInputError(f"{path}: {problem}")
    return tuple(tuple(level) for level in levels)


def resolve_hierarchy(name: str | None, scene_levels: Sequence[Sequence[str]] | None = None
                      ) -> tuple[str, Levels]:
    """Return (label, levels): the preset `name`, else the scene's levels, else the default.

    Raises:
        InvalidInputError: `name` is no preset.
    """
    if name is not None:
        if name not in HIERARCHIES:
            raise InvalidInputError(f"--hierarchy must be one of {', '.join(HIERARCHIES)}, got "
                                    f"{name!r}")
        return name, HIERARCHIES[name]
    if scene_levels:
        return "scene", check_levels(scene_levels, "controller.levels")
    return DEFAULT_HIERARCHY, HIERARCHIES[DEFAULT_HIERARCHY]
