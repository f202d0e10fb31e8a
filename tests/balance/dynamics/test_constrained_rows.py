"""Fig. 7.5: which support rows are constrained, on the G1's own kinematics (7.31).

(a) a shin plate and a knee point on the same shank: the knee's row is one of the plate's; (b) a
foot and a knee with friction on one leg: redundant for one force direction, the one the two
ankle joints cannot move the knee point along (cross-checked against the joint axes); (c) the
remedy, a frictionless knee normal to the shin: full row rank.
"""

from __future__ import annotations

import numpy as np
import pytest

from balance.control.mcb_controller import SupportTask
from balance.dynamics.com_jacobian_workspace import ComJacobianWorkspace
from balance.dynamics.robot_model import RobotModel
from balance.dynamics.support_rank import constrained_rows, support_rank
from balance.robots import builtin_profile
from scenes.contacts import DEFAULT_PYRAMID, PointSceneContact, RectangleSceneContact


@pytest.fixture(scope="module")
def g1() -> RobotModel:
    robot = RobotModel(builtin_profile("g1"))
    standing = robot.profile.standing_vector(robot.joint_names)
    robot.update(robot.configuration(base_position=[0, 0, 0.76], base_quat_wxyz=[1, 0, 0, 0],
                                     joints=standing))
    return robot


def _contact(robot: RobotModel, frame: str, *, friction: float, plate: bool = False):
    pose = robot.frame_transform(frame)
    common = {"name": frame, "position": tuple(pose.translation),
              "quat_wxyz": tuple(pose.quat_wxyz), "friction": friction,
              "pyramid": DEFAULT_PYRAMID}
    if plate:
        extent = robot.profile.frame(frame)
        return RectangleSceneContact(extent_x=extent.extent_x, extent_y=extent.extent_y,
                                     model="thesis", **common)
    return PointSceneContact(**common)


def _rank(robot: RobotModel, contacts):
    names = [c.name for c in contacts]
    supports = [SupportTask.from_contact(c.to_contact(), c.name) for c in contacts]
    kin = ComJacobianWorkspace(robot, names)
    kin.update()
    bases = [s.reduction().basis for s in supports]
    rotations = np.stack([s.surface_rotation for s in supports])
    rank = support_rank(names, bases, rotations, kin.frame_jacobians,
                        kin.joint.reshape(len(names), 6, -1))
    return rank, constrained_rows(bases, rotations, kin.frame_jacobians)


def test_a_knee_point_on_the_shin_plates_shank_is_dropped(g1) -> None:
    """(a) left_shin (6 rows) then left_knee (frictionless: 1 row), both on the left knee link:
    rank 6 of 7; the plate keeps its 6 rows, the knee keeps none, its normal force (the knee
    frame's z in world axes, 1e-9) is redundant with left_shin."""
    rank, _ = _rank(g1, [_contact(g1, "left_shin", friction=0.5, plate=True),
                         _contact(g1, "left_knee", friction=0.0)])
    assert (rank.rank, rank.rows, rank.full) == (6, 7, False)
    selection = rank.selection
    assert [b.shape[1] for b in selection.bases] == [6, 0] and selection.rows == 6
    (dropped,) = selection.redundant
    assert dropped.support == "left_knee" and dropped.redundant_with == ("left_shin",)
    normal = g1.frame_transform("left_knee").rotation[:, 2]
    np.testing.assert_allclose(np.abs(dropped.world[:3]), np.abs(normal), atol=1e-9)
    assert np.linalg.norm(dropped.world[3:]) < 1e-9
    assert rank.to_dict()["dropped"][0]["redundant_with"] == ["left_shin"]
    assert rank.to_dict()["constrained_rows"] == {"left_shin": 6, "left_knee": 0}


def test_a_foot_and_a_knee_with_friction_are_redundant_along_the_shank(g1) -> None:
    """(b) left_foot (6 rows) then left_knee with friction (3 force rows): rank 8 of 9. The
    dropped force direction d is the one the knee point cannot move along with the foot fixed:
    orthogonal (1e-6) to the knee point's velocity about each ankle joint axis, omega_j x
    (p_knee - p_j), from the joints' own axes and anchors. It runs within 25 deg of the shank
    (knee point to ankle)."""
    rank, rows = _rank(g1, [_contact(g1, "left_foot", friction=0.5, plate=True),
                            _contact(g1, "left_knee", friction=0.5)])
    assert (rank.rank, rank.rows) == (8, 9)
    (dropped,) = rank.selection.redundant
    assert dropped.support == "left_knee" and dropped.redundant_with == ("left_foot",)
    d = dropped.world[:3] / np.linalg.norm(dropped.world[:3])
    knee = g1.frame_position("left_knee")
    data, model = g1.data, g1.model
    for joint in ("left_ankle_pitch_joint", "left_ankle_roll_joint"):
        j = model.getJointId(joint)
        placement = data.oMi[j]
        local = {"JointModelRX": [1, 0, 0], "JointModelRY": [0, 1, 0]}[
            model.joints[j].shortname()]
        axis = placement.rotation @ np.array(local, dtype=float)
        velocity = np.cross(axis, knee - placement.translation)
        assert abs(d @ velocity) < 1e-6 * np.linalg.norm(velocity), joint
    shank = g1.frame_position("left_foot") - knee
    assert np.degrees(np.arccos(abs(d @ shank) / np.linalg.norm(shank))) < 25.0
    assert np.linalg.matrix_rank(np.vstack(rows)) == 8


def test_a_frictionless_knee_normal_to_the_shin_gives_full_rank(g1) -> None:
    """(c) both feet and both knees as frictionless points (7.3.2 E1): 14 of 14 rows, none
    dropped."""
    rank, _ = _rank(g1, [_contact(g1, "left_foot", friction=0.5, plate=True),
                         _contact(g1, "right_foot", friction=0.5, plate=True),
                         _contact(g1, "left_knee", friction=0.0),
                         _contact(g1, "right_knee", friction=0.0)])
    assert (rank.rank, rank.rows, rank.full) == (14, 14, True)
    assert rank.selection.redundant == () and rank.selection.rows == 14


def test_validate_says_which_knee_rows_are_not_constrained() -> None:
    """knees-confined-space with friction on the knees (mu 0.5) is overdetermined: rank 16 of
    18; `validate` says so in a note naming each knee's redundant force (about along the shank:
    (0.85, 0, 0.52) world, the shins lean 45 deg) and the foot it duplicates, and the JSON keeps
    2 rows of each knee and all 6 of each foot."""
    import dataclasses

    from balance.validate import ValidationSettings, validate_scene
    from scenes import load_library_scene

    scene = load_library_scene("knees_confined_space")
    scene = dataclasses.replace(scene, contacts=tuple(
        dataclasses.replace(c, friction=0.5) if "knee" in c.name else c for c in scene.contacts))
    report = validate_scene(scene, settings=ValidationSettings(duration=0.3))
    (note,) = [n for n in report.notes if "support Jacobian" in n]
    assert "rank 16 of 18" in note
    assert ("left_knee: force along (+0.85, +0.00, +0.52) [world] is redundant with left_foot"
            in note)
    rank = report.to_dict()["support_rank"]
    assert rank["constrained_rows"] == {"left_foot": 6, "right_foot": 6, "left_knee": 2,
                                        "right_knee": 2}
    assert [d["support"] for d in rank["dropped"]] == ["left_knee", "right_knee"]
