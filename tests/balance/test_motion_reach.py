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
    for name in ("motion-kneel", "motion-lift-foot-hand-on-wall", "motion-com-sinusoid"):
        check_reach(load_library_scene(name), g1)
