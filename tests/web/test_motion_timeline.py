"""The playback's timeline: the phase at the slider's time, a contact event added there."""

from __future__ import annotations

import numpy as np
import pytest

from scenes import load_library_scene
from scenes.motion_phases import phases
from web.edits import EditRejected, apply_edit
from web.motion_edits import AddContactEvent, phase_at, phase_caption
from web.playback import Playback


class _Handle:
    """A GUI element: a value, options, flags, and the callbacks registered on it."""

    def __init__(self, value=None, **kwargs) -> None:
        self.value, self.disabled, self.content, self.options = value, False, "", ()
        self.__dict__.update(kwargs)
        self.callbacks = []

    def on_update(self, callback) -> None:
        self.callbacks.append(callback)

    on_click = on_update

    def fire(self) -> None:
        for callback in self.callbacks:
            callback(None)


class _Gui:
    def add_slider(self, *_, initial_value=0.0, **kw):
        return _Handle(initial_value, **{k: v for k, v in kw.items() if k == "disabled"})

    def add_button(self, *_, **kw):
        return _Handle(**{k: v for k, v in kw.items() if k == "disabled"})

    def add_markdown(self, content):
        return _Handle(content=content)

    def add_dropdown(self, _, options, **kw):
        return _Handle(options[0], options=options,
                       **{k: v for k, v in kw.items() if k == "disabled"})


def test_the_caption_names_the_phase_at_the_slider() -> None:
    """motion-lift-foot at 3.0 s: phase 2 of 3 (break right_foot, 2.5-3.65 s),
    on the left foot and the hand; before 0 the first phase, after the end the last."""
    timeline = phases(load_library_scene("motion-lift-foot"))
    assert phase_at(timeline, 3.0).index == 1
    assert phase_caption(timeline, 3.0) == ("**Phase 2/3** break right_foot (2.5-3.65 s): "
                                            "left_foot, right_hand")
    assert phase_at(timeline, -1.0).index == 0 and phase_at(timeline, 99.0).index == 2
    assert phase_caption((), 1.0) == ""


def test_playback_adds_an_event_at_the_slider_time() -> None:
    """After a run is loaded, the slider's time and the chosen contact and action go to the
    session as an AddContactEvent; the caption follows the slider."""
    got = []
    playback = Playback(_Gui(), pose=lambda q: None, on_event=got.append)
    assert playback.add_event.disabled
    playback.load(np.array([0.0, 1.0, 2.0, 3.0]), np.zeros((4, 3)))
    scene = load_library_scene("motion-lift-foot")
    playback.timeline(phases(scene), tuple(c.name for c in scene.contacts))
    assert not playback.add_event.disabled
    assert playback.event_contact.options == ("left_foot", "right_foot", "right_hand")
    playback.slider.value = 3.0
    playback.slider.fire()
    assert playback.phase.content.startswith("**Phase 2/3** break right_foot")
    playback.event_contact.value, playback.event_action.value = "right_hand", "break"
    playback.add_event.fire()
    assert got == [AddContactEvent(3.0, "right_hand", "break")]


def test_the_event_edits_the_scene_or_is_refused_in_one_line() -> None:
    """Adding a break of the hand at 4.5 s gives a fourth phase from 5 s; making the right foot
    at 3.5 s overlaps its make at 3.4 s and is refused; a first event on a scene without a
    motion makes one long enough to hold it."""
    scene = load_library_scene("motion-lift-foot")
    edited = apply_edit(scene, AddContactEvent(4.5, "right_hand", "break"))
    assert not isinstance(edited, EditRejected)
    assert [p.start for p in phases(edited)] == pytest.approx([0.0, 2.5, 3.65, 5.0])
    assert phases(edited)[-1].contacts == ("left_foot", "right_foot")
    refused = apply_edit(scene, AddContactEvent(3.5, "right_foot", "make"))
    assert isinstance(refused, EditRejected)
    assert "motion.contacts[2]" in refused.message and "\n" not in refused.message
    flat = load_library_scene("flat-double-support")
    first = apply_edit(flat, AddContactEvent(1.0, "right_foot", "break"))
    assert not isinstance(first, EditRejected)
    assert first.motion.duration == pytest.approx(2.75)
    assert [p.contacts for p in phases(first)] == [("left_foot", "right_foot"), ("left_foot",)]
