"""Trajectory playback: a time slider (and a play button) that poses the robot meshes.

The trajectory's ``qpos`` rows are MuJoCo configurations recorded every ``qpos_every`` steps;
the slider picks the row nearest to the chosen time [s]. Under it, the phase of the scene's
motion at that time (its name, span and supports), and a contact make/break to add there.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from scenes.motion_phases import Phase
from web.motion_edits import AddContactEvent, phase_caption

__all__ = ["Playback", "frame_index"]


def frame_index(times: np.ndarray, t: float) -> int:
    """Index of the recorded frame nearest to time `t` [s] (times ascending, shape (n,))."""
    if times.size == 0:
        return 0
    return int(np.clip(np.searchsorted(times, t), 0, times.size - 1))


class Playback:
    """Slider and play button of one tab.

    Args:
        gui: the tab's Viser GUI API.
        pose: called with a MuJoCo qpos (nq,) to pose the drawn robot.
    """

    def __init__(self, gui: Any, pose: Callable[[np.ndarray], None],
                 on_event: Callable[[AddContactEvent], None] | None = None) -> None:
        self._pose = pose
        self._qpos = np.zeros((0, 0))
        self._times = np.zeros(0)
        self._phases: tuple[Phase, ...] = ()
        self._playing = threading.Event()
        self.slider = gui.add_slider("Time [s]", min=0.0, max=1.0, step=0.02, initial_value=0.0,
                                     disabled=True)
        self.phase = gui.add_markdown("")
        self.play = gui.add_button("Play trajectory", disabled=True)
        self.event_contact = gui.add_dropdown("Event contact", ("-",), disabled=True,
                                              hint="A contact of the scene to make or break")
        self.event_action = gui.add_dropdown("Event", ("break", "make"), disabled=True,
                                             hint="make: becomes a support; break: released "
                                                  "(thesis 6.7.3, 0.25 s per ramp)")
        self.add_event = gui.add_button("Add contact event at this time", disabled=True,
                                        hint="Insert the make/break into the scene's motion at "
                                             "the slider's time (Validate again to see it)")
        self.slider.on_update(lambda _: self._show(float(self.slider.value)))
        self.play.on_click(lambda _: self._start())
        if on_event is not None:
            self.add_event.on_click(lambda _: on_event(AddContactEvent(
                float(self.slider.value), str(self.event_contact.value),
                str(self.event_action.value))))

    def timeline(self, phases: tuple[Phase, ...], contacts: tuple[str, ...]) -> None:
        """Show the motion's `phases` under the slider and offer `contacts` for new events."""
        self._phases = phases
        if contacts:
            self.event_contact.options = contacts
            self.event_contact.value = contacts[0]
        enabled = bool(contacts) and self.frames > 0
        self.event_contact.disabled = self.event_action.disabled = not enabled
        self.add_event.disabled = not enabled
        self.phase.content = phase_caption(phases, float(self.slider.value))

    @property
    def frames(self) -> int:
        """Number of recorded frames loaded."""
        return int(self._qpos.shape[0])

    def load(self, times: np.ndarray, qpos: np.ndarray) -> None:
        """Load frames: times (n,) [s] and MuJoCo configurations (n, nq); show the first."""
        self._times = np.asarray(times, dtype=float)
        self._qpos = np.asarray(qpos, dtype=float)
        if self.frames == 0:
            return
        self.slider.max = float(max(self._times[-1], 1e-3))
        self.slider.step = float(max(self._times[-1] / 200.0, 1e-3))
        self.slider.disabled = self.play.disabled = False
        self.slider.value = 0.0
        self._show(0.0)

    def _show(self, t: float) -> None:
        if self.frames:
            self._pose(self._qpos[frame_index(self._times, t)])
        if self._phases:
            self.phase.content = phase_caption(self._phases, t)

    def _start(self) -> None:
        if self._playing.is_set() or not self.frames:
            return
        self._playing.set()

        def loop() -> None:
            start = time.perf_counter()
            try:
                while (t := time.perf_counter() - start) <= self._times[-1]:
                    self.slider.value = round(t / self.slider.step) * self.slider.step
                    time.sleep(0.04)
                self.slider.value = float(self.slider.max)
            finally:
                self._playing.clear()

        threading.Thread(target=loop, daemon=True, name="stancelab-playback").start()
