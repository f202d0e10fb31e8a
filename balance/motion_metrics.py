"""Per-phase metrics of a motion's run: one row per phase of :func:`scenes.motion_phases.phases`.

For each phase [start, end): whether it passed (no fall: the CoM error beyond the fall distance
or a surface support tipped while it is one; no failed QP, no slip beyond the
tolerance in it), the largest CoM error |x_c - x_c,d| [m], each active support's smallest
simulated normal force [N] (read from the end of its make transition, as a support), its slip
and the largest per-step torque change max_j |tau_j(k) - tau_j(k-1)| [N·m] (after settling).

Slip is measured from where the contact was made: a foot put down again is anchored where it
landed (its position at the end of the make), not where it stood at t = 0.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from balance.sim.metrics import TIP_ANGLE, RunMetrics
from balance.sim.trajectory import Trajectory
from scenes.motion_phases import Phase, phases
from scenes.scene import Scene

__all__ = ["TORQUE_STEP_LIMIT", "PhaseMetrics", "SupportWindows", "by_phase",
           "phase_metrics", "support_windows", "with_phase_metrics"]


TORQUE_STEP_LIMIT = 5.0
"""Largest per-step change of any joint torque [N·m] per 1 ms step that counts as smooth
through a contact transition (V7: "no torque jumps"). The G1's transitions of the library
scenes stay under 4.2 N·m (docs/scene-format.md); the same foot break and make switched at
once (durations 0) jumps by 8.7-9.6 N·m, with the 6.7.3 ramps by 0.2 N·m
(tests/balance/test_motion_validation.py)."""


@dataclass(frozen=True)
class PhaseMetrics:
    """The metrics of one phase (see the module docstring); forces [N], lengths [m]."""

    phase: Phase
    passed: bool
    fell: bool
    com_error_max: float
    min_normal_force: Mapping[str, float]
    slip_max: float
    slip: Mapping[str, float]
    torque_step_max: float
    qp_failures: int

    def to_dict(self) -> dict[str, object]:
        """The ``phases`` entry of ``validate --json``."""
        return {**self.phase.to_dict(), "passed": self.passed, "fell": self.fell,
                "com_error_max": self.com_error_max,
                "min_normal_force": dict(self.min_normal_force), "slip_max": self.slip_max,
                "slip": dict(self.slip),
                "torque_step_max": self.torque_step_max, "qp_failures": self.qp_failures}


@dataclass(frozen=True)
class SupportWindows:
    """Per support, when it is a full support and where its slip is measured from.

    Attributes:
        supporting: (T, psi_sup) bool.
        anchors: (T, psi_sup, 3) [m], world frame.
    """

    supporting: np.ndarray
    anchors: np.ndarray


def support_windows(scene: Scene, tr: Trajectory) -> SupportWindows:
    """When each support is fully made (outside its transitions) and where it was made."""
    motion = scene.motion
    steps, names = tr.time.size, tr.support_names
    supporting = np.ones((steps, len(names)), dtype=bool)
    anchors = np.repeat(tr.frame_positions[:1], steps, axis=0)
    if motion is None:
        return SupportWindows(supporting, anchors)
    for k, name in enumerate(names):
        events = [e for e in motion.contacts if e.contact == name]
        if not events:
            continue
        active = np.full(steps, motion.initially_active(name))
        for event in events:
            inside = (tr.time >= event.t) & (tr.time < event.end)
            active[inside] = False  # in transition: not counted as a support
            after = tr.time >= event.end
            active[after] = event.action == "make"
            if event.action == "make" and after.any():
                first = int(np.argmax(after))
                anchors[first:, k] = tr.frame_positions[first, k]
        supporting[:, k] = active
    return SupportWindows(supporting, anchors)


def phase_metrics(scene: Scene, tr: Trajectory, *, fall_distance: float, slip_tolerance: float,
                  settle: float, sliding: np.ndarray) -> tuple[PhaseMetrics, ...]:
    """Return one :class:`PhaseMetrics` per phase of `scene`'s motion.

    Args:
        scene: the scene (its motion's phases).
        tr: the recorded run.
        fall_distance: CoM error [m] that counts as a fall.
        slip_tolerance: slip [m] above which a phase fails.
        settle: the first seconds excluded from the force minima and the CoM error.
        sliding: (psi_sup,) bool, supports allowed to slide (frictionless).
    """
    windows = support_windows(scene, tr)
    error = np.linalg.norm(tr.com - tr.com_target, axis=1)
    normals = np.einsum("tkj,kj->tk", tr.measured[:, :, :3], tr.normals)
    moved = tr.frame_positions - windows.anchors
    moved -= np.einsum("tkj,kj->tk", moved, tr.normals)[..., None] * tr.normals[None]
    slip = np.linalg.norm(moved, axis=2)
    slip[~(windows.supporting & (normals > 1.0))] = 0.0
    slip[:, sliding] = 0.0
    torque_step = np.zeros(tr.time.size)
    torque_step[1:] = np.abs(np.diff(tr.torques, axis=0)).max(axis=1)
    cosine = np.einsum("tkj,kj->tk", tr.frame_rotations[:, :, :, 2], tr.normals)
    areas = np.array([scene.contact(n).has_area for n in tr.support_names], dtype=bool)
    tipped = ((cosine < np.cos(TIP_ANGLE)) & windows.supporting & areas[None]).any(axis=1)
    fallen = np.flatnonzero((error > fall_distance) | tipped)
    fall_time = float(tr.time[fallen[0]]) if fallen.size else np.inf
    names = list(tr.support_names)
    out = []
    for phase in phases(scene):
        inside = (tr.time >= phase.start) & (tr.time < phase.end)
        if not inside.any():
            continue
        settled = inside & (tr.time >= settle) & (tr.time < fall_time)
        window = settled if settled.any() else inside
        forces = {}
        for name in phase.contacts:
            k = names.index(name)
            held = window & windows.supporting[:, k]
            forces[name] = float(normals[held, k].min()) if held.any() else float("nan")
        fell = bool(phase.start <= fall_time < phase.end) or fall_time < phase.start
        failures = int(np.count_nonzero(~tr.qp_solved[inside]))
        slips = {name: float(slip[inside, names.index(name)].max(initial=0.0))
                 for name in phase.contacts}
        slip_max = max(slips.values(), default=0.0)
        out.append(PhaseMetrics(phase, not fell and failures == 0 and slip_max <= slip_tolerance,
                                fell, float(error[window].max()), forces, slip_max, slips,
                                float(torque_step[window].max()), failures))
    return tuple(out)


def with_phase_metrics(metrics: RunMetrics, rows: tuple[PhaseMetrics, ...], notes: list[str]
                       ) -> RunMetrics:
    """The run's metrics with slip and force minima read as the phases read them.

    A support's force minimum is taken only while it is a support, its slip from where it was
    made (a lifted foot carries no force and moves by design). Adds a note naming the first
    phase that did not pass.
    """
    slip: dict[str, float] = {}
    forces: dict[str, float] = {}
    for row in rows:
        for name, force in row.min_normal_force.items():
            if not math.isnan(force):
                forces[name] = min(forces.get(name, math.inf), force)
    for name in metrics.slip:
        slip[name] = max((r.slip[name] for r in rows if name in r.slip), default=0.0)
    failed = next((r for r in rows if not r.passed), None)
    if failed is not None:
        why = ("the robot fell" if failed.fell else
               f"{failed.qp_failures} QP failures" if failed.qp_failures else
               f"a support slipped {failed.slip_max * 1e3:.1f} mm")
        notes.append(f"phase {failed.phase.index + 1} ({failed.phase.name}, "
                     f"{failed.phase.start:g}-{failed.phase.end:g} s) failed: {why}")
    return dataclasses.replace(
        metrics, slip_max=max((r.slip_max for r in rows), default=0.0),
        slip={**metrics.slip, **slip},
        min_normal_force={**metrics.min_normal_force, **forces})


def by_phase(scene: Scene, tr: Trajectory, metrics: RunMetrics, settings: Any,
             notes: list[str]) -> tuple[RunMetrics, tuple[PhaseMetrics, ...]]:
    """The run's metrics as the phases read them, and the phase rows.

    Unchanged and () without a motion; `settings` is the
    :class:`~balance.validate.ValidationSettings`. Adds notes.
    """
    if scene.motion is None:
        return metrics, ()
    sliding = np.array([c.friction == 0.0 for c in scene.contacts], dtype=bool)
    rows = phase_metrics(scene, tr, fall_distance=settings.fall_distance,
                         slip_tolerance=settings.slip_tolerance, settle=settings.settle,
                         sliding=sliding)
    if settings.duration < scene.motion.duration:
        notes.append(f"the run stops at {settings.duration:g} s, before the motion ends "
                     f"({scene.motion.duration:g} s)")
    return with_phase_metrics(metrics, rows, notes), rows
