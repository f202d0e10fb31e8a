"""A scene's ``table:`` in the MuJoCo world: a heavy box the hands push along world +x (6.5).

* The table is a body on a slide joint along world x (its qpos after the robot's), of the
  scene's mass, whose joint friction loss is the table's Coulomb friction on the floor [N]: it
  stays put until the hands push harder than that, then slides (it carries no floor contact).
* Its box geom's -x face stands 1 cm ahead of each pushing load's frame origin in the posture;
  each such frame carries a 1 cm sphere pad. Pads and table collide only with each other
  (contype/conaffinity bit 3) and without friction (condim 1): the table pushes back along -x.
* :func:`table_schedule` moves the pushing loads' interaction set points ``reach`` along +x
  over ``ramp`` (the thesis's hand set points 25 cm forward against the table).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np

from balance.robots.profile import RobotProfile
from feasibility.spatial import Transform
from scenes.scene import Scene
from scenes.table_block import SceneTable

__all__ = ["TABLE", "TablePlacement", "add_table", "place_table", "table_displacement",
           "table_force", "table_schedule"]

TABLE = "table"
"""Name of the table's body, joint and geom."""
PAD_RADIUS = 0.01
"""[m] of the pads on the pushing frames."""
_BIT = 4  # contype/conaffinity of table and pads: they collide with nothing else
_HALF_DEPTH, _HALF_HEIGHT, _SIDE = 0.3, 0.1, 0.15  # m: box half depth (x) and height, y margin


@dataclass(frozen=True)
class TablePlacement:
    """The table as built: which bodies push it.

    Attributes:
        pad_bodies: robot body ids carrying the pads (one per pushing load).
        pad_points: pad centres in their bodies' frames [m], (n, 3).
    """

    pad_bodies: tuple[int, ...]
    pad_points: np.ndarray


def _pushing_frames(scene: Scene, table: SceneTable) -> list[str]:
    links = {ld.name: ld.link for ld in scene.loads}
    return [str(links[name]) for name in table.loads]


def add_table(spec: mujoco.MjSpec, scene: Scene, profile: RobotProfile) -> None:
    """Add the table of `scene` and a pad on each pushing frame.

    Its face is at the loads' points as written; :func:`place_table` places it exactly.
    """
    table = scene.table
    if table is None:
        return
    points = np.array([ld.point for ld in scene.loads if ld.name in table.loads], float)
    half_width = 0.5 * float(np.ptp(points[:, 1])) + _SIDE
    body = spec.worldbody.add_body()
    body.name = TABLE
    body.pos = [float(points[:, 0].max()) + PAD_RADIUS + _HALF_DEPTH,
                float(points[:, 1].mean()), float(points[:, 2].mean())]
    body.mass = table.mass
    body.inertia = [table.mass * (half_width**2 + _HALF_HEIGHT**2) / 3,
                    table.mass * (_HALF_DEPTH**2 + _HALF_HEIGHT**2) / 3,
                    table.mass * (_HALF_DEPTH**2 + half_width**2) / 3]
    body.explicitinertial = True
    joint = body.add_joint()
    joint.name = TABLE
    joint.type = mujoco.mjtJoint.mjJNT_SLIDE
    joint.axis = [1.0, 0.0, 0.0]
    joint.frictionloss = table.friction
    geom = body.add_geom()
    geom.name = TABLE
    geom.type = mujoco.mjtGeom.mjGEOM_BOX
    geom.size = [_HALF_DEPTH, half_width, _HALF_HEIGHT]
    geom.rgba = [0.6, 0.45, 0.3, 1.0]
    geom.contype = geom.conaffinity = _BIT
    geom.condim = 1
    geom.density = 0.0
    for name in _pushing_frames(scene, table):
        frame = profile.frame(name)
        pad = spec.body(frame.body).add_geom()
        pad.name = f"table_pad:{name}"
        pad.type = mujoco.mjtGeom.mjGEOM_SPHERE
        pad.size = [PAD_RADIUS, 0, 0]
        pad.pos = list(frame.translation)
        pad.contype = pad.conaffinity = _BIT
        pad.condim = 1
        pad.density = 0.0


def place_table(model: mujoco.MjModel, data: mujoco.MjData, scene: Scene) -> TablePlacement:
    """Move the table's face to touch the foremost pad; return the pads' bodies and points.

    `data` is at the posture (after ``mj_forward``); `scene` has a table.
    """
    table = scene.table
    if table is None:
        raise ValueError(f"scene {scene.name!r} has no table")
    pads = [model.geom(f"table_pad:{name}").id for name in _pushing_frames(scene, table)]
    front = float(data.geom_xpos[pads, 0].max()) + PAD_RADIUS
    body = model.body(TABLE).id
    model.body_pos[body, 0] = front + _HALF_DEPTH
    mujoco.mj_forward(model, data)
    return TablePlacement(tuple(int(model.geom_bodyid[g]) for g in pads),
                          model.geom_pos[pads].copy())


def table_displacement(model: mujoco.MjModel, data: mujoco.MjData) -> float:
    """Return how far the table has slid along +x [m]."""
    return float(data.qpos[model.joint(TABLE).qposadr[0]])


def table_force(model: mujoco.MjModel, data: mujoco.MjData) -> float:
    """Return the total force [N] the pads push on the table with (along +x, world)."""
    geom = model.geom(TABLE).id
    total, wrench = 0.0, np.zeros(6)
    for i in range(data.ncon):
        contact = data.contact[i]
        if geom in (contact.geom1, contact.geom2):
            mujoco.mj_contactForce(model, data, i, wrench)
            normal = contact.frame[:3] * wrench[0]  # from geom1 on geom2
            total += float(normal[0] if contact.geom2 == geom else -normal[0])
    return total


def table_schedule(table: SceneTable, controller, inner: Callable | None = None
                   ) -> Callable[[float, object], None]:
    """Return schedule(t, controller) moving the pushing loads' set points.

    They move ``table.offset(t)`` along +x from where they are now (then `inner` runs).
    """
    start = {task.name: task.transform_target_to_world for task in controller.interactions
             if task.name in table.loads}

    def schedule(t: float, ctl) -> None:
        shift = np.array([table.offset(t), 0.0, 0.0])
        for name, target in start.items():
            ctl.set_interaction_target(name, Transform(target.rotation,
                                                       target.translation + shift))
        if inner is not None:
            inner(t, ctl)

    return schedule
