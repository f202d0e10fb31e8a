"""Playback picks the recorded frame nearest to the slider time."""

from __future__ import annotations

import numpy as np

from web.playback import frame_index


def test_frame_index() -> None:
    """Times before, between and after the records map to valid frame indices."""
    times = np.array([0.0, 0.02, 0.04, 0.06])
    assert frame_index(times, -1.0) == 0
    assert frame_index(times, 0.0) == 0
    assert frame_index(times, 0.03) == 2
    assert frame_index(times, 0.06) == 3
    assert frame_index(times, 9.0) == 3
    assert frame_index(np.zeros(0), 1.0) == 0
