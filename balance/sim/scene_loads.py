"""A scene's loads as wrenches on robot bodies: which body, which point on it, which wrench.

Every load of a scene acts in simulation at its own point, fixed on one robot body from the
posture on: the body its ``link`` names (a profile contact frame: its body, the point at the
frame's origin, where the posture puts it; a model body or site: that body, the point where the
scene puts it), else the body nearest the point in the posture (nearest body CoM or collision
or visual geom centre). MuJoCo applies ``xfrc_applied`` at the body's CoM, so each step the
load's wrench (f; tau about its point p) becomes (f; tau + (p - x_com) x f) there.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from balance.exceptions import SimulationError
from balance.robots.profile import RobotProfile
from feasibility.exceptions import InvalidInputError
from scenes.exceptions import SceneError
from scenes.scene import SceneLoad

__all__ = ["AppliedLoad", "LoadApplier", "apply_loads", "load_frame_targets", "place_loads"]


@dataclass(frozen=True)
class AppliedLoad:
    """One load as simulated.

    Attributes:
        name: the scene load's name.
        body: MuJoCo body it acts on.
        frame: the robot frame at its point (a profile frame, or ``load:<name>``).
        point: application point [m], world frame, in the posture.
        local_point: the same point in the body's frame [m].
        wrench: (f [N], tau [N·m]) on the robot about `point`, world axes (as simulated).
    """

    name: str
    body: str
    frame: str
    point: np.ndarray
    local_point: np.ndarray
    wrench: np.ndarray

    def to_dict(self) -> dict[str, object]:
        """Return {name, body, point, wrench} (SI, world frame) for ``validate --json``."""
        return {"name": self.name, "body": self.body, "point": self.point.tolist(),
                "wrench": self.wrench.tolist()}


def load_frame_targets(loads: Sequence[SceneLoad], profile: RobotProfile,
                       support_frames: set[str]) -> dict[str, np.ndarray]:
    """Return profile frame -> world point [m] for the loads whose ``link`` is a profile frame.

    The posture puts each such frame's origin on its load's point; a frame that is also a
    support (its pose is the contact's) or that two loads name gets no target.
    """
    names = {f.name for f in profile.contact_frames}
    targets: dict[str, np.ndarray] = {}
    for load in loads:
        if load.link in names and load.link not in support_frames:
            if load.link in targets:
                raise InvalidInputError(f"loads name frame {load.link!r} twice: give them one "
                                        "point (one load), or name a body")
            targets[load.link] = np.array(load.point, dtype=float)
    return targets


def _robot_bodies(model: mujoco.MjModel, root: int) -> np.ndarray:
    return np.flatnonzero((model.body_rootid == root) & (np.arange(model.nbody) > 0))


def _nearest_body(model: mujoco.MjModel, data: mujoco.MjData, bodies: np.ndarray,
                  point: np.ndarray) -> int:
    """The robot body whose CoM or a geom centre is nearest `point` [m] (world)."""
    geoms = np.flatnonzero(np.isin(model.geom_bodyid, bodies))
    candidates = np.concatenate([data.xipos[bodies], data.geom_xpos[geoms]])
    owners = np.concatenate([bodies, model.geom_bodyid[geoms]])
    return int(owners[np.argmin(np.linalg.norm(candidates - point, axis=1))])


def place_loads(loads: Sequence[SceneLoad], profile: RobotProfile, model: mujoco.MjModel,
                data: mujoco.MjData, *, frame_origin, scale: float = 1.0,
                root_body: str, file: str = "<scene>") -> list[AppliedLoad]:
    """Return each load on its body, `data` at the posture (after ``mj_forward``).

    Args:
        loads: the scene's loads.
        profile: the robot (its contact frames).
        model: the MuJoCo model of the world.
        data: its data at the posture.
        frame_origin: profile frame name -> its origin [m] in the posture (world frame).
        scale: factor on every wrench (the robot-to-scene mass ratio of a rescaled scene).
        root_body: the robot's floating base body (its subtree holds the robot's bodies).
        file: the scene's file, for messages.

    Raises:
        SceneError: a ``link`` is neither a contact frame, a body nor a site of the robot (one
            line naming ``loads[i].link``; `file` names the scene).
    """
    frames = {f.name: f for f in profile.contact_frames}
    bodies = _robot_bodies(model, model.body(root_body).id)
    placed = []
    for index, load in enumerate(loads):
        point = np.array(load.point, dtype=float)
        wrench = scale * np.array(load.wrench, dtype=float)
        frame = f"load:{load.name}"
        if load.link in frames:
            body = model.body(frames[load.link].body).id
            origin = np.asarray(frame_origin(load.link), float)
            wrench[3:] += np.cross(point - origin, wrench[:3])  # about the frame's origin
            point, frame = origin, load.link
        elif load.link is not None:
            body = _named_body(model, load, frames, file, index)
        else:
            body = _nearest_body(model, data, bodies, point)
        local = data.xmat[body].reshape(3, 3).T @ (point - data.xpos[body])
        placed.append(AppliedLoad(load.name, model.body(body).name, frame, point, local, wrench))
    return placed


def _named_body(model: mujoco.MjModel, load: SceneLoad, frames, file: str, index: int) -> int:
    for kind, lookup in ((mujoco.mjtObj.mjOBJ_BODY, None), (mujoco.mjtObj.mjOBJ_SITE, "site")):
        found = mujoco.mj_name2id(model, kind, load.link)
        if found >= 0:
            return found if lookup is None else int(model.site_bodyid[found])
    raise SceneError(file, f"loads[{index}].link",
                     f"{load.link!r} is not a contact frame ({', '.join(frames)}), body or site "
                     "of the robot")


class LoadApplier:
    """Writes the loads' wrenches into ``data.xfrc_applied`` at each step (body-fixed points)."""

    def __init__(self, model: mujoco.MjModel, loads: Sequence[AppliedLoad]) -> None:
        self.ids = np.array([model.body(load.body).id for load in loads], dtype=int)
        self.local = np.array([load.local_point for load in loads]).reshape(-1, 3)
        self.wrench = np.array([load.wrench for load in loads]).reshape(-1, 6)
        self.scale = np.ones(len(loads))  # per load, the fraction acting (a motion's events)

    def __call__(self, data: mujoco.MjData) -> None:
        """Add each load's scaled wrench, moved to its body's CoM, to ``data.xfrc_applied``."""
        for k, body in enumerate(self.ids):
            point = data.xpos[body] + data.xmat[body].reshape(3, 3) @ self.local[k]
            force = self.scale[k] * self.wrench[k, :3]
            data.xfrc_applied[body, :3] += force
            data.xfrc_applied[body, 3:] += self.scale[k] * self.wrench[k, 3:] + np.cross(
                point - data.xipos[body], force)


def apply_loads(model: mujoco.MjModel, loads: Sequence[AppliedLoad]) -> LoadApplier:
    """Return the per-step applier of `loads` (checks their bodies exist)."""
    for load in loads:
        if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, load.body) < 0:
            raise SimulationError(f"load {load.name!r}: the world has no body {load.body!r}")
    return LoadApplier(model, loads)
