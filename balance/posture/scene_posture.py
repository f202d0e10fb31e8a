"""A scene's posture: the contact tasks of its contacts, its CoM target, an initial guess."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from balance.dynamics.robot_model import RobotModel
from balance.exceptions import PostureUnreachable
from balance.posture.frame_pose_task import FramePoseTask
from balance.posture.solve_posture import PostureResult, solve_posture
from balance.robots.soles import contact_frame_name
from feasibility.exceptions import EmptySetError, NumericalError
from feasibility.spatial import Transform
from feasibility.stance import build_stance_wrench_set, optimal_com
from scenes.contacts import SceneContact
from scenes.scene import Scene
from scenes.to_stance import scene_to_stance

__all__ = ["contact_frame_name", "default_com_target", "optimal_com_xy", "solve_scene_posture"]


def optimal_com_xy(scene: Scene) -> np.ndarray | None:
    """Return the most robust horizontal CoM [m] (world x, y) of `scene`, or None.

    The minimiser of V_P = sum 1/d_k over the slice of P(A, b) (6.96)-(6.99), from the slice's
    Chebyshev centre (:func:`feasibility.stance.optimal_com`); None when the slice has no
    interior (no CoM is strictly feasible) or V_P has no minimiser (an unbounded slice).
    """
    stance = scene_to_stance(scene)
    try:
        return optimal_com(stance, build_stance_wrench_set(stance)).point
    except (EmptySetError, NumericalError):
        return None


def default_com_target(scene: Scene, *, height: float) -> np.ndarray:
    """Return the scene's ``com`` [m], world frame, or the most robust CoM at `height`.

    The most robust CoM is :func:`optimal_com_xy`, at `height` [m] above the mean contact
    height; without one (no strictly feasible CoM), the mean of the contact positions.
    """
    if scene.com is not None:
        return np.array(scene.com, dtype=float)
    positions = np.array([c.position for c in scene.contacts], dtype=float)
    centre = positions.mean(axis=0)
    best = optimal_com_xy(scene)
    if best is not None:
        centre[:2] = best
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
                        hand_targets: dict[str, npt.ArrayLike] | None = None,
                        restarts: int = 5) -> PostureResult:
    """Solve the posture of `scene` for `robot` (contacts on their poses, CoM on target).

    Args:
        scene: the scene (contacts with world poses and ``link`` frames).
        robot: the robot model (its data is used as scratch space).
        com_target: overrides the scene's CoM target [m], world frame.
        hand_targets: extra frame -> position [m] tasks (hands holding a load).
        restarts: further starts (joints perturbed around standing) tried before the posture
            counts as unreachable (a Gauss-Newton solve can stall at a joint limit).

    Raises:
        RobotModelError: a contact names a frame the robot's profile lacks.
        PostureUnreachable: from every start; names the contact that is off and by how much
            (of the start that came closest).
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
    failures: list[PostureUnreachable] = []
    for seed in _seeds(q0, robot, restarts):
        try:
            return solve_posture(robot, contacts=tasks, com_target=target, q_initial=seed,
                                 joints_reference=standing, extra=extra)
        except PostureUnreachable as exc:  # try the next start before giving up
            failures.append(exc)
    best = min(failures, key=_worst_contact_residual)
    raise PostureUnreachable(f"{best} from {len(failures)} starts", best.residuals)


def _worst_contact_residual(failure: PostureUnreachable) -> float:
    return max((v for k, v in failure.residuals.items() if k.startswith("contact:")),
               default=0.0)


def _seeds(q0: np.ndarray, robot: RobotModel, restarts: int):
    """Yield the standing start, then `restarts` starts with the joints perturbed (seeded).

    Each perturbation draws every joint uniformly within +-0.4 rad of the standing angle,
    clipped to the joint limits (numpy's default_rng(k), k = 1..restarts: reproducible).
    """
    yield q0
    for k in range(1, restarts + 1):
        rng = np.random.default_rng(k)
        seed = q0.copy()
        joints = seed[7:] + rng.uniform(-0.4, 0.4, size=seed.size - 7)
        seed[7:] = np.clip(joints, robot.q_lower, robot.q_upper)
        yield seed
