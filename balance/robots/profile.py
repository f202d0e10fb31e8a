"""`RobotProfile`: what the balance layer needs to know about one humanoid model.

A profile names the model file (MJCF; the same file builds the Pinocchio and the MuJoCo model), the
floating base body, the contact frames the robot can use, a standing posture and default gains.
Writing one for any MJCF humanoid is the documented way to add a robot.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Literal

import numpy as np

from balance.control.gains import McbGains
from balance.exceptions import RobotModelError
from feasibility.spatial import Transform

__all__ = ["ContactFrame", "RobotProfile"]


@dataclass(frozen=True, kw_only=True)
class ContactFrame:
    """A frame on the robot's surface where a contact can be made.

    Attributes:
        name: frame name used in scenes (``link:``), e.g. "left_foot".
        body: MJCF body the frame is fixed to.
        translation: frame origin [m] in the body frame.
        quat_wxyz: frame orientation (w, x, y, z) in the body frame; z is the surface normal
            pointing into the robot, x the long side (house convention).
        kind: "rectangle" (soles, with `extent_x`/`extent_y`), "point" (hands, knees, elbows) or
            "polygon".
        extent_x: (x_min, x_max) [m] of a sole in this frame, matching the collision geometry.
        extent_y: (y_min, y_max) [m].
        pad: whether validation gives the frame a contact pad (a sphere at a point, a thin box
            with a surface contact's outline); default: every frame but a rectangle (a sole,
            whose collision geometry touches).
        compliant_axes: the frame's axes (0-2 translation x, y, z, 3-5 rotation) held by a
            Cartesian compliance rather than by its support, where the support transmits no
            wrench (toe-off, 9.1.2: all but z); () for an ordinary support frame.
    """

    name: str
    body: str
    translation: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quat_wxyz: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    kind: Literal["rectangle", "point", "polygon"] = "point"
    extent_x: tuple[float, float] | None = None
    extent_y: tuple[float, float] | None = None
    pad: bool | None = None
    compliant_axes: tuple[int, ...] = ()

    @property
    def needs_pad(self) -> bool:
        """Whether validation adds a contact pad on the robot (see ``pad``)."""
        return self.kind != "rectangle" if self.pad is None else self.pad

    @property
    def transform_frame_to_body(self) -> Transform:
        """Pose of the frame in its body: p_body = R p_frame + translation."""
        return Transform.from_quat_wxyz(translation=self.translation, quat_wxyz=self.quat_wxyz)


@dataclass(frozen=True, kw_only=True)
class RobotProfile:
    """One robot: model file, base body, contact frames, standing posture, default gains.

    Attributes:
        name: short name ("g1").
        model_path: resolver of the MJCF file (called lazily so that profiles import no assets).
        base_body: the floating base body (its free joint is the first joint).
        contact_frames: the frames scenes may name.
        standing_posture: joint name -> angle [rad]; joints not named stand at 0.
        base_height: base height [m] above flat ground in the standing posture (initial guess).
        gains: default MCB gains for this robot.
        hand_frames: names of the two hand frames (left, right) used for interaction loads.
        collision_geoms: geoms whose collisions the model disables (contype = conaffinity = 0)
            but that must touch the surfaces (Apollo's sole boxes); the world builder enables
            them.
    """

    name: str
    model_path: Callable[[], Path]
    base_body: str
    contact_frames: tuple[ContactFrame, ...]
    standing_posture: Mapping[str, float] = field(default_factory=dict)
    base_height: float = 0.75
    gains: McbGains = field(default_factory=McbGains)
    hand_frames: tuple[str, str] = ("left_hand", "right_hand")
    collision_geoms: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        names = [frame.name for frame in self.contact_frames]
        if len(set(names)) != len(names):
            raise RobotModelError(f"robot {self.name!r}: contact frame names repeat: {names}")
        object.__setattr__(self, "standing_posture",
                           MappingProxyType(dict(self.standing_posture)))

    def frame(self, name: str) -> ContactFrame:
        """Return the contact frame `name`.

        Raises:
            RobotModelError: listing the frames the profile has.
        """
        for frame in self.contact_frames:
            if frame.name == name:
                return frame
        raise RobotModelError(f"robot {self.name!r} has no contact frame {name!r}; its frames "
                              f"are {', '.join(f.name for f in self.contact_frames)}")

    def standing_vector(self, joint_names: tuple[str, ...]) -> np.ndarray:
        """Return the standing posture [rad] ordered as `joint_names`, shape (n,)."""
        return np.array([self.standing_posture.get(name, 0.0) for name in joint_names])
