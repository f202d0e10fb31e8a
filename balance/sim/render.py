"""Headless video of a validation run (MuJoCo renderer on EGL, frames piped to ffmpeg).

Needs ``MUJOCO_GL=egl`` (set here when unset) and an ``ffmpeg`` executable; when either is
missing, :class:`RenderUnavailable` says which, and callers skip the video.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np

from balance.exceptions import SimulationError

__all__ = ["RenderUnavailable", "render_video"]


class RenderUnavailable(SimulationError):
    """Rendering is not possible here (no EGL, no ffmpeg)."""


def render_video(scene, report, path: Path, *, width: int = 640, height: int = 480,
                 fps: int = 50) -> None:
    """Render `report.trajectory` of `scene` to the .mp4 `path`.

    Raises:
        RenderUnavailable: no ffmpeg, or the OpenGL context cannot be created.
    """
    os.environ.setdefault("MUJOCO_GL", "egl")
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        raise RenderUnavailable("ffmpeg is not installed")
    import mujoco

    from balance.validate import ValidationSettings, prepare_validation

    prepared = prepare_validation(scene, ValidationSettings(robot=report.robot))
    model, data = prepared.world.model, prepared.world.data
    try:
        renderer = mujoco.Renderer(model, height=height, width=width)
    except Exception as exc:  # no GL context
        raise RenderUnavailable(f"cannot create an OpenGL context ({exc})") from exc
    trajectory = report.trajectory
    dt = trajectory.qpos_every * prepared.world.timestep
    stride = max(1, int(round(1.0 / (fps * dt))))
    process = subprocess.Popen(
        [ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s",
         f"{width}x{height}", "-r", str(fps), "-i", "-", "-pix_fmt", "yuv420p", str(path)],
        stdin=subprocess.PIPE)
    camera = mujoco.MjvCamera()
    camera.distance, camera.azimuth, camera.elevation = 2.5, 140.0, -15.0
    try:
        for qpos in trajectory.qpos[::stride]:
            data.qpos[:] = qpos
            mujoco.mj_forward(model, data)
            camera.lookat[:] = data.subtree_com[1]
            renderer.update_scene(data, camera)
            frame = np.ascontiguousarray(renderer.render())
            if process.stdin is not None:
                process.stdin.write(frame.tobytes())
    finally:
        if process.stdin is not None:
            process.stdin.close()
        process.wait()
        renderer.close()
