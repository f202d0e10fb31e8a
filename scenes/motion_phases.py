"""A motion's phases: the intervals with one contact set, split at the contact switches.

A contact's support model switches (b_i, thesis 6.7.3 step 2) at its event's
:attr:`~scenes.motion_block.ContactEvent.switch_time`; between two switches the set of active
supports is constant: a :class:`Phase`. This module also gives the CoM set-point path of a
scene (:func:`com_path`) and the cross-field rules of the ``motion:`` block that need the
phases (:func:`phase_problems`).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from scenes.motion_block import Sinusoid, WaypointTrack, motion_problems
from scenes.motion_tracks import SetPointPath, SinusoidPath, knots_from_waypoints
from scenes.scene import Scene

__all__ = ["Phase", "com_path", "free_windows", "load_factor", "phase_problems", "phases"]


@dataclass(frozen=True)
class Phase:
    """An interval [start, end) [s] of the motion with one set of active supports.

    Attributes:
        index: 0-based position in the timeline.
        start, end: [s].
        contacts: the active supports' names, scene order.
        name: "initial" or what began it ("break right_foot", "make right_knee").
    """

    index: int
    start: float
    end: float
    contacts: tuple[str, ...]
    name: str

    def to_dict(self) -> dict[str, object]:
        """Plain data for ``--json``."""
        return {"index": self.index, "name": self.name, "start": self.start, "end": self.end,
                "contacts": list(self.contacts)}


def phases(scene: Scene) -> tuple[Phase, ...]:
    """Return the phases of `scene`'s motion (one phase, the whole run, without a motion).

    Without a motion the one phase lasts 0 s to inf and holds every contact.
    """
    names = [c.name for c in scene.contacts]
    motion = scene.motion
    if motion is None:
        return (Phase(0, 0.0, float("inf"), tuple(names), "initial"),)
    active = {n: motion.initially_active(n) for n in names}
    switches = sorted(motion.contacts, key=lambda e: e.switch_time)
    out: list[Phase] = []
    start, label = 0.0, "initial"
    for event in switches:
        if event.switch_time > start + 1e-12:
            out.append(Phase(len(out), start, event.switch_time,
                             tuple(n for n in names if active[n]), label))
            start, label = event.switch_time, f"{event.action} {event.contact}"
        else:
            label = (f"{event.action} {event.contact}" if label == "initial"
                     else f"{label}, {event.action} {event.contact}")
        active[event.contact] = event.action == "make"
    out.append(Phase(len(out), start, motion.duration, tuple(n for n in names if active[n]),
                     label))
    return tuple(out)


def free_windows(scene: Scene, contact: str) -> list[tuple[float, float, bool]]:
    """Return the intervals (start, end, made_after) [s] where `contact` is not a support.

    An interval runs from the end of a break (or 0 for a contact that starts inactive) to the
    start of the next make (`made_after` True) or to the end of the motion.
    """
    motion = scene.motion
    if motion is None:
        return []
    windows: list[tuple[float, float, bool]] = []
    start = None if motion.initially_active(contact) else 0.0
    for event in motion.contacts:
        if event.contact != contact:
            continue
        if event.action == "break":
            start = event.end
        elif start is not None:
            windows.append((start, event.t, True))
            start = None
    if start is not None:
        windows.append((start, motion.duration, False))
    return windows


def load_factor(scene: Scene, load: str, t: float) -> float:
    """The fraction (in [0, 1]) of `load`'s wrench that acts at time `t` [s]."""
    motion = scene.motion
    if motion is None:
        return 1.0
    value = 1.0 if motion.load_initially_present(load) else 0.0
    for event in motion.loads:
        if event.load != load or event.t > t:
            continue
        target = 1.0 if event.action == "attach" else 0.0
        s = 1.0 if event.ramp <= 0.0 else min(1.0, (t - event.t) / event.ramp)
        value = value + (target - value) * s
    return value


def com_path(scene: Scene, com0: np.ndarray | None = None) -> SetPointPath | SinusoidPath:
    """Return the CoM set-point path [m], world frame, starting at `com0` (default scene.com).

    Raises:
        ValueError: no initial CoM (the caller reports it).
    """
    origin = np.asarray(scene.com if com0 is None else com0, dtype=float)
    motion = scene.motion
    track = None if motion is None else motion.com
    if isinstance(track, Sinusoid):
        return SinusoidPath(track, origin)
    if isinstance(track, WaypointTrack):
        times, positions, _ = knots_from_waypoints(track.waypoints, start_time=0.0,
                                                   start_position=origin, start_rotation=np.eye(3))
        return SetPointPath(times, positions, None, track.interpolation)
    return SetPointPath([0.0], origin[None])


def phase_problems(scene: Scene) -> Iterator[tuple[str, str]]:
    """Yield (field path, problem) of the ``motion:`` block.

    The rules of :func:`~scenes.motion_block.motion_problems`, then: every phase keeps a
    support; a contact's waypoints lie where it is not a support; a relative CoM motion has a
    ``com`` to start at.
    """
    motion = scene.motion
    if motion is None:
        return
    contacts = {c.name for c in scene.contacts}
    tasks = set() if scene.controller is None else {t.name for t in
                                                    scene.controller.interactions}
    problems = list(motion_problems(motion, contacts, {ld.name for ld in scene.loads}, tasks))
    yield from problems
    if problems:
        return
    for phase in phases(scene):
        if not phase.contacts:
            yield "motion.contacts", f"no support is left from {phase.start:g} s to " \
                                     f"{phase.end:g} s ({phase.name})"
    relative = isinstance(motion.com, Sinusoid) or (
        isinstance(motion.com, WaypointTrack) and any(w.position is None
                                                      for w in motion.com.waypoints))
    if relative and scene.com is None:
        yield "com", "is required: motion.com moves the CoM relative to it"
    for k, track in enumerate(motion.interactions):
        if track.name not in contacts:
            continue
        windows = free_windows(scene, track.name)
        for j, point in enumerate(track.waypoints):
            if not any(a < point.t < b or (a == 0.0 == point.t) for a, b, _ in windows):
                spans = ", ".join(f"{a:g}-{b:g} s" for a, b, _ in windows) or "never"
                yield (f"motion.interactions[{k}].waypoints[{j}].t",
                       f"{point.t:g} s: {track.name!r} is a support then (it is free {spans})")
