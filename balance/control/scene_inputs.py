"""A scene's ``controller:`` block as McbController inputs (thesis Table 6.2).

Q_sup per contact, F_sup^def (6.11) and the explicit interaction tasks; the block's gain keys
replace :class:`~balance.control.gains.McbGains` fields directly.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from balance.control.gains import McbGains
from balance.control.mcb_controller import InteractionTask
from balance.dynamics.robot_model import RobotModel
from balance.robots.profile import RobotProfile
from feasibility.exceptions import InvalidInputError
from feasibility.spatial import Transform, rpy_to_matrix
from scenes.controller_block import SceneController
from scenes.scene import Scene

__all__ = ["block_interactions", "support_default", "support_weights"]


def support_weights(scene: Scene, gains: McbGains) -> list[tuple[float, ...]]:
    """Q_sup's diagonal per contact: the block's entry for it, its 'default', else the gains'."""
    given = dict(scene.controller.q_sup) if scene.controller is not None else {}
    fallback = given.get("default", gains.q_sup)
    return [given.get(c.name, fallback) for c in scene.contacts]


def support_default(scene: Scene, robot: RobotModel, frame_of: Mapping[str, str],
                     gravity: float) -> np.ndarray | None:
    """F_sup^def (psi_sup, 6) world axes (6.11) from the block, or None (zero).

    ``auto``: the minimum-norm distribution of the weight in the posture, F = (Ad_sup^T)^+ m g0;
    explicit: each contact's wrench in its contact axes, rotated to the world.
    """
    block = scene.controller
    if block is None or block.support_default == "zero":
        return None
    if block.support_default == "auto":
        com = robot.com()
        columns = []
        for contact in scene.contacts:
            r = robot.frame_position(frame_of[contact.name]) - com
            cross = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
            columns.append(np.block([[np.eye(3), np.zeros((3, 3))], [cross, np.eye(3)]]))
        weight = np.array([0.0, 0.0, robot.mass * gravity, 0.0, 0.0, 0.0])
        return (np.linalg.pinv(np.hstack(columns)) @ weight).reshape(-1, 6)
    given = dict(block.support_default)
    out = np.zeros((len(scene.contacts), 6))
    for k, contact in enumerate(scene.contacts):
        if contact.name in given:
            rotation = contact.transform_contact_to_world.rotation
            local = np.asarray(given[contact.name], float)
            out[k] = np.concatenate([rotation @ local[:3], rotation @ local[3:]])
    return out


def block_interactions(block: SceneController, robot: RobotModel, profile: RobotProfile
                        ) -> list[InteractionTask]:
    """The block's explicit interaction tasks (frames of the profile; set points world)."""
    frames = {f.name for f in profile.contact_frames}
    tasks = []
    for k, task in enumerate(block.interactions):
        if task.frame not in frames:
            raise InvalidInputError(f"controller.interactions[{k}].frame: {task.frame!r} is not a "
                                    f"contact frame of robot {profile.name!r}")
        rotation = (robot.frame_transform(task.frame).rotation if task.rpy is None
                    else rpy_to_matrix(task.rpy))
        tasks.append(InteractionTask(
            task.name, task.frame, Transform(rotation, np.array(task.position, float)),
            np.zeros(6) if task.feedforward is None else np.array(task.feedforward, float),
            None if task.stiffness is None else np.array(task.stiffness, float),
            None if task.damping is None else np.array(task.damping, float)))
    return tasks
