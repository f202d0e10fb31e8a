"""Headless video of a validation run: MuJoCo's renderer on EGL, frames encoded with PyAV.

PyAV's wheels carry their own FFmpeg libraries, so no ``ffmpeg`` executable is needed. The
OpenGL backend is MuJoCo's ``MUJOCO_GL`` (``egl`` unless the user set it, see balance/__init__.py);
when no OpenGL context can be created, :class:`RenderUnavailable` says so and callers skip the
video.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import numpy as np

from balance.exceptions import SimulationError

__all__ = ["RenderUnavailable", "VideoSettings", "render_video"]


class RenderUnavailable(SimulationError):
    """Rendering is not possible here (no OpenGL context)."""


@dataclass(frozen=True)
class VideoSettings:
    """Frame size [px], frame rate [Hz] and the tracking camera (distance [m], angles [deg])."""

    width: int = 640
    height: int = 480
    fps: int = 50
    distance: float = 2.5
    azimuth: float = 140.0
    elevation: float = -15.0


def frame_times(n_samples: int, sample_dt: float, fps: int) -> np.ndarray:
    """Indices of the trajectory samples (every `sample_dt` s) shown at `fps` frames per second."""
    stride = max(1, int(round(1.0 / (fps * sample_dt))))
    return np.arange(0, n_samples, stride)


def render_video(scene, report, path: Path, settings: VideoSettings = VideoSettings(), *,
                 robot: str | None = None) -> int:
    """Render `report.trajectory` of `scene` to the H.264 .mp4 `path`; returns the frame count.

    `robot` is the robot name or profile file the run used (default: ``report.robot``).

    The camera looks at the robot's CoM (world frame) from a fixed azimuth/elevation. The
    file is written next to `path` and renamed into place, so a failed render leaves nothing.

    Raises:
        RenderUnavailable: the OpenGL context cannot be created.
    """
    import av
    import mujoco

    from balance.validate import ValidationSettings, prepare_validation

    model = report.model
    if model is None:  # a report without its model: build the world again (posture included)
        model = prepare_validation(scene, ValidationSettings(robot=robot or report.robot)
                                   ).world.model
    data = mujoco.MjData(model)
    try:
        renderer = mujoco.Renderer(model, height=settings.height, width=settings.width)
    except (mujoco.FatalError, RuntimeError) as exc:  # no GL context (mjr_makeContext, EGL)
        raise RenderUnavailable(f"cannot create an OpenGL context ({exc})") from exc
    trajectory = report.trajectory
    sample_dt = trajectory.qpos_every * model.opt.timestep
    shown = frame_times(len(trajectory.qpos), sample_dt, settings.fps)
    camera = mujoco.MjvCamera()
    camera.distance, camera.azimuth = settings.distance, settings.azimuth
    camera.elevation = settings.elevation
    path = Path(path)
    partial = path.with_name(f".{path.name}.partial.mp4")
    try:
        with av.open(str(partial), mode="w") as container:
            stream = container.add_stream("libx264", rate=Fraction(settings.fps))
            stream.width, stream.height, stream.pix_fmt = settings.width, settings.height, "yuv420p"
            for index in shown:
                data.qpos[:] = trajectory.qpos[index]
                mujoco.mj_forward(model, data)
                camera.lookat[:] = data.subtree_com[1]
                renderer.update_scene(data, camera)
                frame = av.VideoFrame.from_ndarray(np.ascontiguousarray(renderer.render()),
                                                   format="rgb24")
                container.mux(stream.encode(frame))
            container.mux(stream.encode(None))
        partial.replace(path)
    finally:
        renderer.close()
        partial.unlink(missing_ok=True)
    return len(shown)
