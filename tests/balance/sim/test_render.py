"""Video rendering says why it cannot run here, or writes a file."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from balance.sim.render import RenderUnavailable, render_video
from balance.validate import ValidationSettings, validate_scene
from scenes import load_library_scene


def test_video_is_written_or_unavailable_is_explained(tmp_path: Path) -> None:
    """Without ffmpeg (or EGL) RenderUnavailable names the missing piece; with both, a non-empty
    .mp4 appears."""
    scene = load_library_scene("flat_double_support")
    report = validate_scene(scene, settings=ValidationSettings(duration=0.2))
    path = tmp_path / "run.mp4"
    if shutil.which("ffmpeg") is None:
        with pytest.raises(RenderUnavailable, match="ffmpeg"):
            render_video(scene, report, path)
        return
    try:
        render_video(scene, report, path)
    except RenderUnavailable as exc:
        assert "OpenGL" in str(exc)
        return
    assert path.stat().st_size > 0
