"""`ServerSettings`: where the Viser server listens and how live updates are computed."""

from __future__ import annotations

import glob
from dataclasses import dataclass
from typing import Literal

from feasibility.exceptions import InvalidInputError

__all__ = ["LIGHT_DPR", "ServerSettings", "has_gpu_device"]

LIGHT_DPR = 0.5
"""Device pixel ratio of the 3D view with light graphics (a quarter of the pixels to shade)."""
_GPU_DEVICES = ("/dev/dri/renderD*", "/dev/nvidia[0-9]*")


def has_gpu_device() -> bool:
    """True when this machine has a GPU render device (a local browser can use WebGL on it).

    Without one (a VM, a container, a server) the browser renders WebGL in software
    (SwiftShader), where a full-graphics frame takes about a second.
    """
    return any(glob.glob(pattern) for pattern in _GPU_DEVICES)

LivePolygonMethod = Literal["ray_shooting", "slice", "lp"]
Graphics = Literal["auto", "light", "full"]


@dataclass(frozen=True, kw_only=True)
class ServerSettings:
    """Options of `stancelab web` (frozen; each default lives here only).

    Attributes:
        host: interface to bind; 127.0.0.1 (this machine only) unless you mean to share it.
        port: TCP port; 0 picks a free one (the bound port is what ``run_app`` prints).
        live_method: support polygon method used while dragging (ray shooting is the fastest).
        robustness: also solve the force-robustness SOCP after each edit (in the background).
        show_robot: draw the robot's meshes (loading a model takes about a second).
        pose_on_load: when a scene with a robot is opened or loaded (and `show_robot`), solve
            its posture in the background and stand the robot in it.
        validation_duration: simulated time [s] of a "Validate" run.
        graphics: "light" (no shadows, no environment map, half resolution: for software
            WebGL, where each full frame takes about a second), "full", or "auto" (light on a
            machine without a GPU device, see :func:`has_gpu_device`).
        save_dir: the one folder Load and Save as may use (None: the scene's folder, or the
            working directory for a built-in scene).
        keep_edits: store each tab's edited scene in the browser and start a reloaded tab from
            it (off for clients that are not browsers, e.g. the benchmark's).
        exact_port: fail when `port` is busy instead of binding another (the command does;
            port 0 always takes any free port).
    """

    host: str = "127.0.0.1"
    port: int = 8080
    live_method: LivePolygonMethod = "ray_shooting"
    robustness: bool = True
    show_robot: bool = True
    pose_on_load: bool = True
    validation_duration: float = 2.0
    graphics: Graphics = "auto"
    save_dir: str | None = None
    keep_edits: bool = True
    exact_port: bool = True

    @property
    def light_graphics(self) -> bool:
        """True for light graphics: "light", or "auto" on a machine without a GPU device."""
        if self.graphics == "auto":
            return not has_gpu_device()
        return self.graphics == "light"

    def __post_init__(self) -> None:
        if not 0 <= self.port <= 65535:
            raise InvalidInputError(f"port must be in [0, 65535], got {self.port}")
        if self.live_method not in ("ray_shooting", "slice", "lp"):
            raise InvalidInputError(
                f"live_method must be one of lp, ray_shooting, slice, got {self.live_method!r}")
        if self.graphics not in ("auto", "light", "full"):
            raise InvalidInputError(
                f"graphics must be one of auto, full, light, got {self.graphics!r}")
        if not self.validation_duration > 0:
            raise InvalidInputError(
                f"validation_duration must be > 0 [s], got {self.validation_duration}")
