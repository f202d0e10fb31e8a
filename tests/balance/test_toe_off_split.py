"""Toe-off (9.1.2): the rear foot's toe frame is supported along z only, compliant in 5 DoF."""

from __future__ import annotations

import math

import numpy as np
import pytest

from balance.control.dof_split import supported_world_axes
from balance.control.mcb_controller import SupportTask
from balance.validate import ValidationSettings, prepare_validation, validate_scene
from feasibility.exceptions import InvalidInputError
from scenes import load_library_scene
from scenes.contacts import DEFAULT_PYRAMID, PointSceneContact


@pytest.fixture(scope="module")
def toe_off():
    return load_library_scene("toe_off")


def test_the_toe_gets_a_compliance_on_all_but_the_supported_normal(toe_off) -> None:
    """The toe is a frictionless point: its support carries f_z only, so the compliance holding
    the foot has the interaction stiffness on x, y and the rotations and none on z; the foot is
    posed toe-down by beta_toe = 20 deg (the toe frame's z on the floor normal, 0.01 rad)."""
    prepared = prepare_validation(toe_off, ValidationSettings())
    tasks = {t.name: t for t in prepared.controller.interactions}
    task = tasks["right_toe:compliance"]
    assert task.frame == "right_toe"
    np.testing.assert_array_equal(task.stiffness, [800.0, 800.0, 0.0, 20.0, 20.0, 20.0])
    np.testing.assert_array_equal(task.damping, [30.0, 30.0, 0.0, 1.0, 1.0, 1.0])
    sole = prepared.robot.frame_transform("right_foot").rotation
    assert math.degrees(math.acos(sole[2, 2])) == pytest.approx(20.0, abs=0.6)
    assert "left_foot:compliance" not in tasks


def test_the_toe_off_stance_holds_with_the_split(toe_off) -> None:
    """Over 2 s: the toe slips < 2 mm, the heel stays lifted (the toe frame's z within 2 deg of
    the floor normal at the end, measured 1.0 deg), the toe's commanded force is its normal
    only and the simulated one matches it
    within 10 % (measured < 1 N)."""
    report = validate_scene(toe_off, settings=ValidationSettings(duration=2.0))
    assert report.passed and report.metrics.slip["right_toe"] < 2e-3
    tr = report.trajectory
    k = tr.support_names.index("right_toe")
    rotation = tr.frame_rotations[-1, k]
    assert math.degrees(math.acos(np.clip(rotation[2, 2], -1, 1))) < 2.0  # measured 1.0 deg
    window = tr.time > 1.0
    commanded = tr.commanded[window, k, :3].mean(axis=0)
    measured = tr.measured[window, k, :3].mean(axis=0)
    assert np.abs(commanded[:2]).max() < 1e-6
    assert np.linalg.norm(measured - commanded) < 0.1 * commanded[2]


def test_an_inclined_toe_surface_cannot_be_split_by_world_axes() -> None:
    """The compliance's stiffness is diagonal in world axes: a toe on a 10 deg slope is refused
    in one line; on level ground the supported axis is world z alone."""
    level = PointSceneContact(name="toe", position=(0.0, 0.0, 0.0), friction=0.0,
                              pyramid=DEFAULT_PYRAMID)
    mask = supported_world_axes(SupportTask.from_contact(level.to_contact(), "right_toe"))
    assert mask.tolist() == [False, False, True, False, False, False]
    slope = PointSceneContact(name="toe", position=(0.0, 0.0, 0.0), friction=0.0,
                              pyramid=DEFAULT_PYRAMID, rpy=(0.0, math.radians(10.0), 0.0))
    with pytest.raises(InvalidInputError, match="'toe'.*inclined"):
        supported_world_axes(SupportTask.from_contact(slope.to_contact(), "right_toe"))


def test_what_the_support_carries_is_left_out_of_the_compliance() -> None:
    """On the toe frame: a point with friction carries the 3 forces, so the compliance keeps
    the rotations only; a rectangle carries all 6, so no compliance is added; a frame without
    compliant axes (the sole) never gets one."""
    from balance.control.dof_split import split_compliances
    from balance.control.gains import McbGains
    from balance.dynamics.robot_model import RobotModel
    from balance.robots import builtin_profile
    from scenes.contacts import RectangleSceneContact

    profile = builtin_profile("g1")
    robot = RobotModel(profile)
    robot.update(robot.configuration(base_position=[0, 0, 0.76], base_quat_wxyz=[1, 0, 0, 0],
                                     joints=profile.standing_vector(robot.joint_names)))
    rubbing = PointSceneContact(name="toe", position=(0.0, 0.0, 0.0), friction=0.5,
                                pyramid=DEFAULT_PYRAMID)
    flat = RectangleSceneContact(name="flat", position=(0.0, 0.0, 0.0), friction=0.5,
                                 pyramid=DEFAULT_PYRAMID, extent_x=(-0.01, 0.01),
                                 extent_y=(-0.01, 0.01), model="thesis")
    supports = [SupportTask.from_contact(rubbing.to_contact(), "right_toe"),
                SupportTask.from_contact(flat.to_contact(), "left_toe"),
                SupportTask.from_contact(flat.to_contact(), "left_foot")]
    (task,) = split_compliances(supports, profile, robot, McbGains())
    assert task.name == "toe:compliance"
    np.testing.assert_array_equal(task.stiffness, [0.0, 0.0, 0.0, 20.0, 20.0, 20.0])
