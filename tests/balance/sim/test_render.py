"""Video rendering writes a decodable H.264 file with one frame per 1/fps s of the run."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from balance.sim.pushes import Push
from balance.sim.render import RenderUnavailable, VideoSettings, frame_times, render_video
from balance.validate import ValidationSettings, validate_scene
from scenes import load_library_scene


def test_frame_times_pick_one_sample_per_frame() -> None:
    """Samples every 2 ms shown at 50 fps: every 10th sample; a slower sampling is never skipped."""
    assert frame_times(101, 0.002, 50).tolist() == list(range(0, 101, 10))
    assert frame_times(5, 0.1, 50).tolist() == [0, 1, 2, 3, 4]


def test_video_decodes_to_the_expected_frames(tmp_path: Path) -> None:
    """A 0.4 s run at 25 fps gives 10 or 11 frames of 160x120; the pushed robot moves between the
    first and the last frame, and no partial file is left behind."""
    av = pytest.importorskip("av")
    scene = load_library_scene("flat_double_support")
    push = Push.parse("torso_link@0.05:0,80,0/0.2")
    report = validate_scene(scene, settings=ValidationSettings(duration=0.4, pushes=(push,)))
    path = tmp_path / "run.mp4"
    settings = VideoSettings(width=160, height=120, fps=25)
    try:
        n_frames = render_video(scene, report, path, settings)
    except RenderUnavailable as exc:  # pragma: no cover - machines without EGL
        pytest.skip(str(exc))
    sample_dt = report.trajectory.qpos_every * 0.001
    assert n_frames == len(frame_times(len(report.trajectory.qpos), sample_dt, 25))
    assert 10 <= n_frames <= 11
    with av.open(str(path)) as container:
        frames = [f.to_ndarray(format="rgb24") for f in container.decode(video=0)]
    assert len(frames) == n_frames
    assert frames[0].shape == (120, 160, 3)
    assert frames[0].std() > 10.0  # not a blank image
    assert np.abs(frames[-1].astype(float) - frames[0]).mean() > 0.5  # the robot moved
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.mp4"]
