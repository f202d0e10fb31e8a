"""Trajectory playback: a time slider (and a play button) that poses the robot meshes.

The trajectory's ``qpos`` rows are MuJoCo configurations recorded every ``qpos_every`` steps;
the slider picks the row nearest to the chosen time [s].
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

import numpy as np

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

    def __init__(self, gui: Any, pose: Callable[[np.ndarray], None]) -> None:
        self._pose = pose
        self._qpos = np.zeros((0, 0))
        self._times = np.zeros(0)
        self._playing = threading.Event()
        self.slider = gui.add_slider("Time [s]", min=0.0, max=1.0, step=0.02, initial_value=0.0,
                                     disabled=True)
        self.play = gui.add_button("Play trajectory", disabled=True)
        self.slider.on_update(lambda _: self._show(float(self.slider.value)))
        self.play.on_click(lambda _: self._start())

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
