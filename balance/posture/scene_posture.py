"""A scene's posture: the contact tasks of its contacts, its CoM target, an initial guess."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from balance.dynamics.robot_model import RobotModel
from balance.posture.frame_pose_task import FramePoseTask
from balance.posture.solve_posture import PostureResult, solve_posture
from feasibility.spatial import Transform
from scenes.contacts import SceneContact
from scenes.scene import Scene

__all__ = ["contact_frame_name", "default_com_target", "solve_scene_posture"]


def contact_frame_name(contact: SceneContact) -> str:
    """Return the robot frame a scene contact is on: its ``link``, else its name."""
    return contact.link if contact.link is not None else contact.name


def default_com_target(scene: Scene, *, height: float) -> np.ndarray:
    """Return the scene's ``com`` [m], world frame, or the most robust point of its polygon.

    Without a ``com``, the target is the mean of the contact positions, `height` [m] above
    their mean height.
    """
    if scene.com is not None:
        return np.array(scene.com, dtype=float)
    positions = np.array([c.position for c in scene.contacts], dtype=float)
    centre = positions.mean(axis=0)
    return np.array([centre[0], centre[1], positions[:, 2].mean() + height])


def _yaw_of(contacts: tuple[SceneContact, ...]) -> float:
    headings = [c.transform_contact_to_world.rotation[:, 0] for c in contacts
                if c.has_area and abs(c.transform_contact_to_world.rotation[2, 2]) > 0.9]
    if not headings:
        return 0.0
    mean = np.mean(headings, axis=0)
    return float(np.arctan2(mean[1], mean[0]))


def solve_scene_posture(scene: Scene, robot: RobotModel, *,
                        com_target: npt.ArrayLike | None = None,
                        hand_targets: dict[str, npt.ArrayLike] | None = None) -> PostureResult:
    """Solve the posture of `scene` for `robot` (contacts on their poses, CoM on target).

    Args:
        scene: the scene (contacts with world poses and ``link`` frames).
        robot: the robot model (its data is used as scratch space).
        com_target: overrides the scene's CoM target [m], world frame.
        hand_targets: extra frame -> position [m] tasks (hands holding a load).

    Raises:
        RobotModelError: a contact names a frame the robot's profile lacks.
        PostureUnreachable: with the residual of every task.
    """
    profile = robot.profile
    tasks = []
    for contact in scene.contacts:
        frame = contact_frame_name(contact)
        robot.frame_id(frame)
        mode = "pose" if contact.has_area else "normal"
        tasks.append(FramePoseTask(frame, contact.transform_contact_to_world, mode=mode))
    standing = profile.standing_vector(robot.joint_names)
    robot.update(robot.configuration(base_position=[0, 0, profile.base_height],
                                     base_quat_wxyz=[1, 0, 0, 0], joints=standing))
    com_height = float(robot.com()[2])
    target = (default_com_target(scene, height=com_height) if com_target is None
              else np.array(com_target, dtype=float))
    feet = [c for c in scene.contacts if c.has_area] or list(scene.contacts)
    centre = np.mean([c.position for c in feet], axis=0)
    yaw = _yaw_of(scene.contacts)
    quat = np.array([np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])
    q0 = robot.configuration(base_position=[target[0], target[1],
                                            centre[2] + profile.base_height],
                             base_quat_wxyz=quat, joints=standing)
    extra = [FramePoseTask(frame, Transform(np.eye(3), position), mode="position")
             for frame, position in (hand_targets or {}).items()]
    return solve_posture(robot, contacts=tasks, com_target=target, q_initial=q0,
                         joints_reference=standing, extra=extra)
