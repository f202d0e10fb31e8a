"""Timeline edits of the browser app: add a contact make/break at the playback slider's time.

Pure (no browser): :func:`with_contact_event` returns the edited scene; the scene rules
(:mod:`scenes.motion_phases`) then judge it like any scene file, so a make of a contact that is
already a support, or one that overlaps its last transition, is refused in one line.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from scenes.motion_block import ContactEvent, SceneMotion
from scenes.motion_phases import Phase
from scenes.scene import Scene

__all__ = ["AddContactEvent", "phase_at", "phase_caption", "with_contact_event"]

TAIL = 1.0
"""Seconds [s] a motion is extended by past a new event's transition when it would not fit."""


@dataclass(frozen=True)
class AddContactEvent:
    """Make or break `contact` from time `t` [s] (the 6.7.3 transition, default durations)."""

    t: float
    contact: str
    action: str


def with_contact_event(scene: Scene, edit: AddContactEvent) -> Scene:
    """Return `scene` with the event inserted in time order (a motion made when it has none).

    The motion's duration grows to the event's end plus :data:`TAIL` when it would not fit.

    Raises:
        SceneError: the edited scene breaks a rule (naming ``motion.contacts[i]...``).
    """
    event = ContactEvent(round(float(edit.t), 3), edit.contact, edit.action)
    motion = scene.motion or SceneMotion(duration=event.end + TAIL)
    events = sorted((*motion.contacts, event), key=lambda e: e.t)
    duration = max(motion.duration, event.end + TAIL)
    return dataclasses.replace(scene, motion=dataclasses.replace(
        motion, contacts=tuple(events), duration=duration))


def phase_at(phases: tuple[Phase, ...], t: float) -> Phase | None:
    """The phase holding time `t` [s] (the last one from its end on), or None without phases."""
    for phase in phases:
        if t < phase.end:
            return phase
    return phases[-1] if phases else None


def phase_caption(phases: tuple[Phase, ...], t: float) -> str:
    """One line for the playback: which phase `t` is in, its span and its supports."""
    phase = phase_at(phases, t)
    if phase is None:
        return ""
    return (f"**Phase {phase.index + 1}/{len(phases)}** {phase.name} "
            f"({phase.start:g}-{phase.end:g} s): {', '.join(phase.contacts)}")
