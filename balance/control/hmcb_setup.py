"""Build an :class:`HmcbController` for `validate --controller hmcb`, and summarise its residuals.

The HMCB gets the MCB's tasks, set points, gains, Q_sup and F_sup^def (the scene's
``controller:`` block, :mod:`balance.control.scene_inputs`); its hierarchy is ``--hierarchy``'s
preset, else the block's ``levels``, else ``confined`` (Table 7.2).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from balance.control.hmcb_controller import HmcbController, HmcbOptions
from balance.control.hmcb_tasks import resolve_hierarchy
from balance.control.mcb_controller import McbController
from balance.control.scene_inputs import support_default, support_weights
from feasibility.exceptions import InvalidInputError
from scenes.scene import Scene

__all__ = ["hmcb_for_validation", "hmcb_from_mcb", "hmcb_residuals", "residual_notes",
           "task_residual_summary"]


def hmcb_from_mcb(mcb: McbController, scene: Scene, hierarchy: str | None,
                  frame_of: Mapping[str, str], gravity: float) -> tuple[HmcbController, str]:
    """Return (the HMCB of `mcb`'s tasks and set points, a note naming its hierarchy).

    Raises:
        InvalidInputError: an unknown `hierarchy` or bad scene levels (one line).
    """
    levels_given = None if scene.controller is None else scene.controller.levels
    label, levels = resolve_hierarchy(hierarchy, levels_given)
    gains = mcb.gains
    controller = HmcbController(
        mcb.robot, supports=mcb.supports, interactions=mcb.interactions,
        com_target=mcb.com_target.copy(), base_rotation_target=mcb.base_rotation_target.copy(),
        joint_targets=mcb.joint_targets,
        options=HmcbOptions(gains=gains, levels=levels, gravity=gravity),
        support_weights=support_weights(scene, gains),
        support_default=support_default(scene, mcb.robot, frame_of, gravity))
    text = " > ".join("+".join(level) for level in controller.levels)
    return controller, f"controller hmcb (thesis 7.2), hierarchy {label}: {text}"


def task_residual_summary(controller: HmcbController, times: np.ndarray, *, settle: float,
                          force_limit: float, until: float | None = None
                          ) -> dict[str, dict[str, object]]:
    """Return per task (not the support): its level and residual delta_t (7.19) over the run.

    Keys per task: level (1 = highest), max_force [N], max_torque [N·m] (the posture task:
    its joint torques), time_of_max [s], sacrificed (|delta_t| above `force_limit` [N] in
    force or 0.1 m x `force_limit` in torque at some step after `settle` and before
    `until`), first_sacrificed [s] or None, sacrificed_time [s]. Steps are `times` (the
    trajectory's, one per controller step).
    """
    log = np.array(controller.residual_log[-len(times):]) if controller.residual_log else None
    out: dict[str, dict[str, object]] = {}
    if log is None or log.shape[0] != len(times):
        return out
    window = times >= settle
    if until is not None:
        window &= times <= until
    dt = float(np.median(np.diff(times))) if len(times) > 1 else 0.0
    level_of = {t: k + 1 for k, level in enumerate(controller.levels) for t in level}
    for k, task in enumerate(controller.tasks):
        norms = np.nan_to_num(log[:, k], nan=0.0)
        force, torque = norms[:, 0], norms[:, 1]
        over = window & ((force > force_limit) | (torque > 0.1 * force_limit))
        size = np.where(window, force + torque, -1.0)
        worst = int(np.argmax(size)) if window.any() else 0
        out[task] = {
            "level": level_of[task],
            "max_force": float(force[window].max()) if window.any() else 0.0,
            "max_torque": float(torque[window].max()) if window.any() else 0.0,
            "time_of_max": float(times[worst]),
            "sacrificed": bool(over.any()),
            "first_sacrificed": float(times[np.argmax(over)]) if over.any() else None,
            "sacrificed_time": float(over.sum() * dt),
        }
    return out


def residual_notes(summary: Mapping[str, Mapping[str, object]]) -> list[str]:
    """One note per sacrificed task of a :func:`task_residual_summary`: when and by how much."""
    notes = []
    for task, entry in summary.items():
        if entry["sacrificed"]:
            notes.append(f"task {task} (level {entry['level']}) was sacrificed from t = "
                         f"{entry['first_sacrificed']:.3f} s for {entry['sacrificed_time']:.3f} s: "
                         f"|delta| up to {entry['max_force']:.1f} N, {entry['max_torque']:.2f} N·m "
                         f"(at t = {entry['time_of_max']:.3f} s)")
    return notes


def hmcb_for_validation(mcb, scene: Scene, settings, frame_of: Mapping[str, str],
                        gravity: float, notes: list[str]):
    """Return `mcb` itself, or its :func:`hmcb_from_mcb` under ``--controller hmcb``.

    Raises:
        InvalidInputError: ``--hierarchy`` without hmcb, or a bad hierarchy (one line).
    """
    if settings.controller != "hmcb":
        if settings.hierarchy is not None:
            raise InvalidInputError(f"--hierarchy needs --controller hmcb, not "
                                    f"{settings.controller!r}")
        return mcb
    controller, note = hmcb_from_mcb(mcb, scene, settings.hierarchy, frame_of, gravity)
    notes.append(note)
    return controller


def hmcb_residuals(prepared, trajectory, settings, weight: float, fall_time: float | None
                   ) -> dict[str, dict[str, object]] | None:
    """Return the run's :func:`task_residual_summary` under hmcb (None otherwise).

    A task counts as sacrificed when |delta_t| exceeds ``settings.delta_c_limit`` of the
    weight `weight` [N] (as the MCB's delta_c, Assumption 6.1).
    """
    if settings.controller != "hmcb":
        return None
    return task_residual_summary(prepared.controller, trajectory.time, settle=settings.settle,
                                 force_limit=settings.delta_c_limit * weight, until=fall_time)
