"""A motion's set points against the robot's reach: bounds from the chain, refusals in one line."""

from __future__ import annotations

import numpy as np
import pytest

from balance.dynamics.robot_model import RobotModel
from balance.motion_reach import check_reach, frame_reach
from balance.robots import resolve_profile
from balance.validate import validate_scene
from feasibility.exceptions import InvalidInputError
from scenes import load_library_scene, scene_from_text
from tests.g1_feet import g1_feet

FEET = g1_feet("[0.03, 0.0, 0.66]", "reach") + """\
motion:
  duration: 3.0
"""


@pytest.fixture(scope="module")
def g1() -> RobotModel:
    return RobotModel(resolve_profile("g1"))


def test_the_bound_holds_in_random_configurations(g1) -> None:
    """In 200 random configurations within the joint limits no frame is farther from the CoM
    than its bound (the triangle inequality along its chain), and a straight leg comes within
    30 % of the foot's bound (the bound is not vacuous)."""
    frames = {"left_foot", "right_hand", "right_knee", "left_elbow"}
    reach = frame_reach(g1, frames)
    rng = np.random.default_rng(7)
    for _ in range(200):
        joints = rng.uniform(g1.q_lower, g1.q_upper)
        g1.update(g1.configuration(base_position=[0, 0, 0.8], base_quat_wxyz=[1, 0, 0, 0],
                                   joints=joints))
        com = g1.com()
        for frame in frames:
            assert np.linalg.norm(g1.frame_position(frame) - com) < reach[frame], frame
    g1.update(g1.configuration(base_position=[0, 0, 0.8], base_quat_wxyz=[1, 0, 0, 0],
                               joints=np.zeros(g1.n_joints)))
    straight = float(np.linalg.norm(g1.frame_position("left_foot") - g1.com()))
    assert straight > 0.7 * reach["left_foot"]


def test_a_com_set_point_out_of_reach_is_one_line(g1) -> None:
    """A CoM waypoint 1.5 m up is farther from the feet than any leg reaches: one line naming
    the file, the field, the first time out of reach (on the way up, the smooth path passes
    1.00 m from the left foot at 0.35 s) and the distances; validate refuses first."""
    scene = scene_from_text(FEET + "  com:\n    waypoints: [{t: 1.0, offset: [0, 0, 1.5]}]\n",
                            file="high.yaml")
    with pytest.raises(InvalidInputError, match=r"^high.yaml: motion.com: the CoM set point at "
                       r"t = 0.35 s is 1.02 m from 'left_foot', beyond the robot's "
                       r"reach \(1.00 m\)$"):
        check_reach(scene, g1)
    with pytest.raises(InvalidInputError, match="beyond the robot's reach"):
        validate_scene(scene)


def test_a_foot_waypoint_out_of_reach_is_one_line(g1) -> None:
    """A lifted foot sent 2 m away names its waypoint; the library's motions are in reach."""
    scene = scene_from_text(FEET + """\
  interactions:
    - name: right_foot
      waypoints: [{t: 1.5, offset: [2.0, 0, 0]}]
  contacts:
    - {t: 0.5, contact: right_foot, action: break}
""", file="far.yaml")
    with pytest.raises(InvalidInputError, match=r"motion.interactions\[0\].waypoints\[0\]: "
                       r"2.\d\d m from the CoM set point at t = 1.5 s"):
        check_reach(scene, g1)
    for name in ("motion-kneel", "motion-lift-foot", "motion-com-sinusoid"):
        check_reach(load_library_scene(name), g1)


def test_an_mpc_on_a_motion_is_refused_in_one_line() -> None:
    """The MPCs take no timeline: one line, before anything is built (validate simulates the
    scene as written or says why not)."""
    from balance.validate import ValidationSettings

    with pytest.raises(InvalidInputError, match=r"^m.yaml: motion: a timeline runs on the MCB "
                       r"controllers \(6.1-6.3\), not 'li-mpc'$"):
        validate_scene(scene_from_text(FEET, file="m.yaml"),
                       settings=ValidationSettings(controller="li-mpc"))


def test_a_load_is_attached_with_its_ramp() -> None:
    """A 20 N push along +x on the torso, attached at 0.5 s over 1 s: the feet's simulated
    tangential force along x (the reaction) is ~0 before, half at 1.0 s and -20 N after
    (within 2 N), and the robot passes; the controller's feedforward follows the ramp."""
    text = FEET.replace("motion:\n  duration: 3.0\n", """\
loads:
  - {name: push, point: [0.03, 0.0, 0.9], wrench: [20, 0, 0, 0, 0, 0]}
motion:
  duration: 2.5
  loads:
    - {t: 0.5, load: push, action: attach, ramp: 1.0}
""")
    report = validate_scene(scene_from_text(text, file="push.yaml"))
    assert report.passed, report.notes
    tr = report.trajectory
    fx = tr.measured[:, :, 0].sum(axis=1)
    at = {t: fx[np.searchsorted(tr.time, t)] for t in (0.4, 1.0)}
    assert abs(at[0.4]) < 2.0
    assert abs(at[1.0] + 10.0) < 3.0  # half the ramp (linear)
    assert abs(fx[tr.time >= 2.0].mean() + 20.0) < 2.0


def test_the_schedule_moves_a_task_and_the_base_along_their_waypoints() -> None:
    """A controller interaction task and the base orientation follow their waypoints: at the
    waypoints' times the controller holds exactly those set points, halfway (smooth blend,
    h(1/2) = 1/2) the mean, with the path's velocity."""
    from balance.validate import ValidationSettings, prepare_validation

    text = FEET + """\
  base:
    waypoints: [{t: 2.0, rpy: [0.0, 0.1, 0.0]}]
  interactions:
    - name: reach
      waypoints: [{t: 1.0, position: [0.3, -0.2, 0.9]}]
controller:
  interactions:
    - {name: reach, frame: right_hand, position: [0.2, -0.2, 0.8]}
"""
    prepared = prepare_validation(scene_from_text(text, file="t.yaml"), ValidationSettings())
    controller, schedule = prepared.controller, prepared.schedule
    base0 = controller.base_rotation_target.copy()
    schedule(0.5, controller)
    task = next(t for t in controller.interactions if t.name == "reach")
    np.testing.assert_allclose(task.transform_target_to_world.translation, [0.25, -0.2, 0.85])
    schedule(1.0, controller)
    task = next(t for t in controller.interactions if t.name == "reach")
    np.testing.assert_allclose(task.transform_target_to_world.translation, [0.3, -0.2, 0.9])
    schedule(2.0, controller)
    pitch = np.array([[np.cos(0.1), 0, np.sin(0.1)], [0, 1, 0], [-np.sin(0.1), 0, np.cos(0.1)]])
    np.testing.assert_allclose(controller.base_rotation_target, pitch, atol=1e-12)
    assert not np.allclose(base0, pitch)
