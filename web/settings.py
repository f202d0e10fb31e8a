"""`ServerSettings`: where the Viser server listens and how live updates are computed."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from feasibility.exceptions import InvalidInputError

__all__ = ["ServerSettings"]

LivePolygonMethod = Literal["ray_shooting", "slice", "lp"]


@dataclass(frozen=True, kw_only=True)
class ServerSettings:
    """Options of `stancelab web` (frozen; each default lives here only).

    Attributes:
        host: interface to bind; 127.0.0.1 (this machine only) unless you mean to share it.
        port: TCP port; 0 picks a free one (the bound port is what ``run_app`` prints).
        live_method: support polygon method used while dragging (ray shooting is the fastest).
        robustness: also solve the force-robustness SOCP after each edit (in the background).
        show_robot: draw the robot's meshes (loading a model takes about a second).
        validation_duration: simulated time [s] of a "Validate" run.
        light_graphics: no shadows and no environment map (for software WebGL, e.g. tests
            in headless chromium, where each frame otherwise takes about a second).
    """

    host: str = "127.0.0.1"
    port: int = 8080
    live_method: LivePolygonMethod = "ray_shooting"
    robustness: bool = True
    show_robot: bool = True
    validation_duration: float = 2.0
    light_graphics: bool = False

    def __post_init__(self) -> None:
        if not 0 <= self.port <= 65535:
            raise InvalidInputError(f"port must be in [0, 65535], got {self.port}")
        if self.live_method not in ("ray_shooting", "slice", "lp"):
            raise InvalidInputError(
                f"live_method must be one of lp, ray_shooting, slice, got {self.live_method!r}")
        if not self.validation_duration > 0:
            raise InvalidInputError(
                f"validation_duration must be > 0 [s], got {self.validation_duration}")
