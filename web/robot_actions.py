"""The app's adapter to balance/: posture generation and MuJoCo validation, or why not.

balance/ is optional at run time for the viewer: when it cannot be imported (a missing
dependency, a module still being written) the buttons report "not available: <reason>"
instead of failing. balance's own errors (all :class:`~feasibility.exceptions.StancelabError`)
come back as one-line messages.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from feasibility.exceptions import StancelabError
from scenes.scene import Scene

__all__ = ["DEFAULT_ROBOT", "ActionFailed", "PostureOutcome", "availability", "parse_pushes",
           "run_validation", "solve_posture_qpos"]

DEFAULT_ROBOT = "g1"
"""Robot used for posture and validation when the scene names none (as balance.validate)."""


@dataclass(frozen=True)
class ActionFailed:
    """A posture or validation request that could not run or did not succeed.

    Attributes:
        message: one line, starting "not available:" when balance/ cannot be used.
    """

    message: str


@dataclass(frozen=True)
class PostureOutcome:
    """A solved posture.

    Attributes:
        robot: the robot name.
        qpos: MuJoCo configuration (nq,), base quaternion (w, x, y, z), world frame.
        residuals: task name -> residual ([m] / [rad]).
    """

    robot: str
    qpos: np.ndarray
    residuals: dict[str, float]


def _import_error(what: str, exc: BaseException) -> ActionFailed:
    return ActionFailed(f"not available: {what} cannot be imported ({type(exc).__name__}: {exc})")


def availability() -> dict[str, str | None]:
    """Return {"posture": reason or None, "validate": reason or None} (None: usable)."""
    out: dict[str, str | None] = {}
    for key, module, name in (("posture", "balance.posture.scene_posture", "solve_scene_posture"),
                              ("validate", "balance.validate", "validate_scene")):
        try:
            imported = __import__(module, fromlist=[name])
            getattr(imported, name)
            out[key] = None
        except ImportError as exc:  # a missing simulation dependency (MuJoCo, Pinocchio)
            out[key] = _import_error(module, exc).message
    return out


def solve_posture_qpos(scene: Scene) -> PostureOutcome | ActionFailed:
    """Solve the scene's posture (contacts on their poses, CoM on target) with balance/.

    Returns:
        The :class:`PostureOutcome`, or :class:`ActionFailed` with the reason.
    """
    try:
        from balance.dynamics.robot_model import RobotModel
        from balance.posture.scene_posture import solve_scene_posture
        from balance.robots import builtin_profile
    except ImportError as exc:  # a missing simulation dependency (MuJoCo, Pinocchio)
        return _import_error("balance posture generation", exc)
    robot_name = scene.robot or DEFAULT_ROBOT
    try:
        robot = RobotModel(builtin_profile(robot_name))
        result = solve_scene_posture(scene, robot)
    except StancelabError as exc:
        return ActionFailed(f"posture failed: {exc}")
    return PostureOutcome(robot_name, np.array(result.qpos, dtype=float),
                          {k: float(v) for k, v in result.residuals.items()})


def parse_pushes(text: str) -> tuple[Any, ...] | ActionFailed:
    """Parse ``"BODY@START:FX,FY,FZ[J][/DUR]; ..."`` (as ``stancelab validate --push``).

    Returns:
        balance's ``Push`` objects (forces [N] or impulses [N·s], world axes), or the reason.
    """
    items = [p.strip() for p in text.split(";") if p.strip()]
    if not items:
        return ()
    try:
        from balance.sim.pushes import Push
    except ImportError as exc:  # a missing simulation dependency (MuJoCo, Pinocchio)
        return _import_error("balance.sim.pushes", exc)
    try:
        return tuple(Push.parse(item) for item in items)
    except StancelabError as exc:
        return ActionFailed(f"pushes: {exc}")


def run_validation(scene: Scene, *, duration: float,
                   progress: Callable[[float], None], pushes: tuple[Any, ...] = (),
                   controller: str = "mcb", hierarchy: str | None = None) -> Any:
    """Run balance's MuJoCo validation of `scene` for `duration` [s] of simulated time.

    Args:
        scene: the scene.
        duration: simulated time [s].
        progress: called with the fraction done in [0, 1] (from the simulation thread).
        pushes: balance ``Push`` objects to apply (see :func:`parse_pushes`).
        controller: the balancing controller (``balance.controller_names.CONTROLLERS``).
        hierarchy: with hmcb, a Table 7.2 preset (None: the scene's levels, else confined).

    Returns:
        balance's ``ValidationReport`` (outcome, metrics, trajectory), or :class:`ActionFailed`.
    """
    try:
        from balance.validate import ValidationSettings, validate_scene
    except ImportError as exc:  # a missing simulation dependency (MuJoCo, Pinocchio)
        return _import_error("balance.validate", exc)
    last = [-1.0]

    def schedule(t: float, _controller: object) -> None:
        fraction = min(max(t / duration, 0.0), 1.0)
        if fraction - last[0] >= 0.02:
            last[0] = fraction
            progress(fraction)

    try:
        settings = ValidationSettings(duration=duration, schedule=schedule, pushes=pushes,
                                      controller=controller, hierarchy=hierarchy)
        report = validate_scene(scene, settings=settings)
    except StancelabError as exc:
        return ActionFailed(f"validation failed: {exc}")
    progress(1.0)
    return report
