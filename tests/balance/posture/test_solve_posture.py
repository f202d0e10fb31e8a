"""Posture generation: contacts on their poses, CoM on target, joint limits, clear failures."""

from __future__ import annotations

import numpy as np
import pytest

from balance.dynamics.robot_model import RobotModel
from balance.exceptions import PostureUnreachable
from balance.posture.scene_posture import solve_scene_posture
from balance.robots import builtin_profile
from scenes import load_library_scene


@pytest.fixture(scope="module")
def robot() -> RobotModel:
    return RobotModel(builtin_profile("g1"))


@pytest.mark.parametrize("name", ["flat_double_support", "one_foot_and_hand", "tilted_feet"])
def test_library_postures_reach_their_contacts(robot: RobotModel, name: str) -> None:
    """Every contact frame lands on its scene pose (< 1 mm, < 0.01 rad), the horizontal CoM on
    the scene's CoM (< 3 mm) and the joints inside their limits."""
    scene = load_library_scene(name)
    result = solve_scene_posture(scene, robot)
    robot.update(result.q)
    for contact in scene.contacts:
        frame = contact.link or contact.name
        pose = robot.frame_transform(frame)
        target = contact.transform_contact_to_world
        assert np.linalg.norm(pose.translation - target.translation) < 1e-3
        if contact.has_area:
            rotation_error = pose.rotation.T @ target.rotation
            assert np.arccos(np.clip((np.trace(rotation_error) - 1) / 2, -1, 1)) < 1e-2
    assert np.linalg.norm(robot.com()[:2] - np.array(scene.com[:2])) < 3e-3
    assert np.all(result.q[7:] >= robot.q_lower - 1e-9)
    assert np.all(result.q[7:] <= robot.q_upper + 1e-9)
    assert result.qpos[3] == result.q[6]  # (w, x, y, z) in MuJoCo order


def test_unreachable_com_raises_with_residuals(robot: RobotModel) -> None:
    """A CoM 1 m beside the feet cannot be reached: PostureUnreachable names the CoM."""
    scene = load_library_scene("flat_double_support").with_com([0.0, 1.0, 0.65])
    with pytest.raises(PostureUnreachable, match="com") as info:
        solve_scene_posture(scene, robot)
    assert info.value.residuals["com"] > 0.1


def test_a_flipped_point_contact_is_off_target(robot: RobotModel) -> None:
    """A point contact's frame with z = -n_d (the hand pressing with its other side) has the
    orientation error 2 = ||z - n_d||, not 0 as z x n_d would give; aligned, it is 0."""
    from balance.posture.frame_pose_task import FramePoseTask
    from feasibility.spatial import Transform

    profile = robot.profile
    robot.update(robot.configuration(base_position=[0, 0, profile.base_height],
                                     base_quat_wxyz=[1, 0, 0, 0],
                                     joints=profile.standing_vector(robot.joint_names)))
    pose = robot.frame_transform("right_hand")
    flip = np.diag([1.0, -1.0, -1.0])  # rotation by pi about x: z -> -z
    flipped = FramePoseTask("right_hand", Transform(pose.rotation @ flip, pose.translation),
                            mode="normal")
    aligned = FramePoseTask("right_hand", pose, mode="normal")
    assert np.linalg.norm(flipped.compute_error(robot)[3:]) == pytest.approx(2.0, abs=1e-12)
    assert np.linalg.norm(aligned.compute_error(robot)) == pytest.approx(0.0, abs=1e-12)
