"""Whether a motion's set points are within the robot's reach (a necessary condition).

A frame is no farther from the CoM than its chain's length from the base plus the CoM's
offset from the base (:func:`frame_reach`, plus :data:`REACH_MARGIN`): reach_i. A CoM set
point farther than reach_i from a contact that supports at that time, or an end-effector set
point farther than reach_i from the CoM set point of its time, cannot be reached: `validate`
refuses the scene in one line (exit 2) before it builds anything.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np

from balance.dynamics.robot_model import RobotModel
from balance.robots.soles import contact_frame_name
from feasibility.exceptions import InvalidInputError
from scenes.motion_phases import com_path, phases
from scenes.scene import Scene

__all__ = ["REACH_MARGIN", "check_motion_run", "check_reach", "frame_reach"]

REACH_MARGIN = 0.05
"""Added to each bound [m] (the CoM moves relative to the base as the limbs move)."""

SAMPLE_PERIOD = 0.05
"""Spacing [s] of the CoM set points tested."""


def frame_reach(robot: RobotModel, frames: set[str]) -> dict[str, float]:
    """Return frame -> an upper bound [m] of its distance from the CoM, whatever the joints.

    The chain's length from the base to the frame (the sum of the joint offsets along it, by
    the triangle inequality), plus the CoM's distance from the base at the zero configuration
    and :data:`REACH_MARGIN`. Leaves the model at the zero configuration (the caller updates
    it again).
    """
    model = robot.model
    q = robot.configuration(base_position=[0.0, 0.0, robot.profile.base_height],
                            base_quat_wxyz=[1.0, 0.0, 0.0, 0.0],
                            joints=np.zeros(robot.n_joints))
    robot.update(q)
    com_offset = float(np.linalg.norm(robot.com() - np.asarray(q[:3], float)))
    out = {}
    for name in frames:
        frame = model.frames[robot.frame_id(name)]
        length = float(np.linalg.norm(frame.placement.translation))
        joint = frame.parentJoint
        while joint > 1:  # joint 1 is the free flyer, 0 the universe
            length += float(np.linalg.norm(model.jointPlacements[joint].translation))
            joint = model.parents[joint]
        out[name] = length + com_offset + REACH_MARGIN
    return out


def _problems(scene: Scene, reach: dict[str, float], frame_of: dict[str, str]
              ) -> Iterator[str]:
    motion = scene.motion
    if motion is None or scene.com is None:
        return
    path = com_path(scene)
    for phase in phases(scene):
        times = np.arange(phase.start, phase.end, SAMPLE_PERIOD)
        for t in times:
            com = path.at(float(t)).position
            for name in phase.contacts:
                contact = scene.contact(name)
                distance = float(np.linalg.norm(com - np.asarray(contact.position)))
                limit = reach[frame_of[name]]
                if distance > limit:
                    yield (f"motion.com: the CoM set point at t = {t:.2f} s is {distance:.2f} m "
                           f"from {name!r}, beyond the robot's reach ({limit:.2f} m)")
                    return
    for k, track in enumerate(motion.interactions):
        if track.name not in frame_of:
            continue
        origin = np.asarray(scene.contact(track.name).position, dtype=float)
        for j, point in enumerate(track.waypoints):
            target = (np.asarray(point.position, float) if point.position is not None else
                      origin + np.asarray(point.offset or (0.0, 0.0, 0.0), float))
            distance = float(np.linalg.norm(target - path.at(point.t).position))
            limit = reach[frame_of[track.name]]
            if distance > limit:
                yield (f"motion.interactions[{k}].waypoints[{j}]: {distance:.2f} m from the CoM "
                       f"set point at t = {point.t:g} s, beyond the robot's reach ({limit:.2f} m)")
                return


def check_reach(scene: Scene, robot: RobotModel) -> None:
    """Raise on the first set point of `scene`'s motion out of `robot`'s reach (module doc).

    Raises:
        InvalidInputError: one line naming the file, the field and the distances.
    """
    if scene.motion is None:
        return
    frame_of = {c.name: contact_frame_name(c) for c in scene.contacts}
    reach = frame_reach(robot, set(frame_of.values()))
    problem = next(_problems(scene, reach, frame_of), None)
    if problem is not None:
        raise InvalidInputError(f"{scene.file}: {problem}")


def check_motion_run(scene: Scene, settings: Any) -> None:
    """Refuse in one line what `validate` cannot run of `scene`'s motion as written.

    A controller other than the MCB's, a set point beyond the robot's reach
    (:func:`check_reach`). Nothing without a motion. `settings` is the
    :class:`~balance.validate.ValidationSettings` (its controller and robot).

    Raises:
        InvalidInputError: naming the file and the field.
    """
    if scene.motion is None:
        return
    if not settings.controller.startswith("mcb"):
        raise InvalidInputError(f"{scene.file}: motion: a timeline runs on the MCB controllers "
                                f"(6.1-6.3), not {settings.controller!r}")
    from balance.robots import resolve_profile
    from balance.robots.soles import DEFAULT_ROBOT

    robot = settings.robot or scene.robot or DEFAULT_ROBOT
    check_reach(scene, RobotModel(resolve_profile(robot)))
