"""A scene's mass and CoM set point on the robot that validates it.

The scene's mass is honoured (the model's masses scaled to it, or the loads scaled for a scene
without a robot), and a scene without ``com`` gets the most robust CoM (6.99) on the robot's
soles at the robot's standing CoM height.
"""

from __future__ import annotations

import numpy as np

from balance.dynamics.robot_model import RobotModel
from balance.posture.scene_posture import optimal_com_xy
from balance.robots.soles import scene_on_soles
from feasibility.exceptions import InvalidInputError
from scenes.scene import Scene

__all__ = ["mass_scales", "optimal_com_target", "standing_com"]


def mass_scales(scene: Scene, robot: RobotModel, notes: list[str], *, explicit_robot: bool
                 ) -> tuple[float, float]:
    """Return (load scale, model mass scale) that make the run honour the scene's mass.

    A scene without a robot is a stance at its own scale: run on the default robot with its
    loads scaled by robot mass / scene mass (when they differ by > 5 %). A scene that names a
    robot and a mass: the model's masses are scaled to it (0.5x-2x; else a one-line refusal).
    """
    if scene.mass_from_robot:
        return 1.0, 1.0
    ratio = scene.mass / robot.mass
    if not explicit_robot:
        if abs(ratio - 1.0) <= 0.05:
            return 1.0, 1.0
        notes.append(f"scene mass {scene.mass:g} kg scaled to the robot's {robot.mass:.1f} kg "
                     "(loads scaled, CoM height from the standing posture)")
        return 1.0 / ratio, 1.0
    if abs(ratio - 1.0) <= 1e-4:
        return 1.0, 1.0
    if not 0.5 <= ratio <= 2.0:
        raise InvalidInputError(f"scene mass {scene.mass:g} kg is {ratio:.2f} times robot "
                                f"{robot.profile.name!r}'s {robot.mass:.2f} kg: validation scales "
                                "the model's masses only from 0.5 to 2 times")
    notes.append(f"the model's masses scaled by {ratio:.4f} to the scene's {scene.mass:g} kg "
                 f"(robot {robot.profile.name!r}: {robot.mass:.2f} kg; gains scaled alike, "
                 "torque limits kept)")
    return 1.0, ratio


def standing_com(scene: Scene, robot: RobotModel, xy) -> np.ndarray:
    """The CoM at horizontal `xy` [m] and the robot's standing CoM height above the contacts."""
    profile = robot.profile
    robot.update(robot.configuration(base_position=[0, 0, profile.base_height],
                                     base_quat_wxyz=[1, 0, 0, 0],
                                     joints=profile.standing_vector(robot.joint_names)))
    height = float(robot.com()[2]) + float(np.mean([c.position[2] for c in scene.contacts]))
    return np.array([xy[0], xy[1], height])


def optimal_com_target(scene: Scene, robot: RobotModel, notes: list[str]) -> np.ndarray:
    """The CoM set point of a scene without ``com``: the most robust CoM on the robot's soles."""
    best = optimal_com_xy(scene_on_soles(scene, robot.profile))
    if best is None:
        best = np.mean([c.position for c in scene.contacts], axis=0)[:2]
        notes.append("the scene gives no CoM and no CoM is strictly feasible: the CoM set point "
                     "is above the contacts' mean")
    else:
        notes.append(f"the scene gives no CoM: using the optimal CoM ({best[0]:.4f}, "
                     f"{best[1]:.4f}) m (min sum 1/d_k over P(A, b)'s slice)")
    return standing_com(scene, robot, best)
