"""The scene posture restarts before it declares a pose unreachable, and says what is off."""

from __future__ import annotations

import math

import pytest

from balance.dynamics.robot_model import RobotModel
from balance.exceptions import PostureUnreachable
from balance.posture.scene_posture import solve_scene_posture
from balance.robots import builtin_profile
from scenes.contacts import DEFAULT_PYRAMID, RectangleSceneContact
from scenes.g1_samples import G1_MASS, feet
from scenes.scene import Scene


def _palm_on_wall(z: float) -> Scene:
    palm = RectangleSceneContact.centred(
        name="right_palm", link="right_palm", position=(0.15, -0.33, z),
        rpy=(-math.pi / 2, 0.0, 0.0), size=(0.08, 0.06), friction=0.5, pyramid=DEFAULT_PYRAMID,
        model="corners")
    return Scene(name="palm-on-wall", contacts=(*feet(), palm), mass=G1_MASS,
                 com=(0.0, -0.05, 0.66), robot="g1")


@pytest.fixture(scope="module")
def robot():
    return RobotModel(builtin_profile("g1"))


@pytest.mark.parametrize("z", [0.85, 0.90, 0.95, 1.05])
def test_a_palm_on_the_wall_is_reachable_at_every_height(robot, z: float) -> None:
    """A palm flat on a wall (normal +y) at z 0.90 and 0.95 m stalled from the standing start
    (1.2-1.4 cm off) while 0.85 and 1.05 converged: with restarts every height converges,
    each contact within the solver's tolerances (1 mm, 0.01 rad)."""
    result = solve_scene_posture(_palm_on_wall(z), robot)
    assert result.converged
    assert result.residuals["contact:right_palm"] < 1e-3 * math.sqrt(2) + 1e-2


def test_an_unreachable_palm_says_which_contact_is_off_by_how_much(robot) -> None:
    """A palm 2.2 m up: unreachable from every start; the message names the palm with its
    distance in cm and its angle in degrees, and the number of starts."""
    with pytest.raises(PostureUnreachable, match=r"right_palm stays \d+\.\d cm and \d+\.\d deg "
                                                 r"off its pose .* from 6 starts"):
        solve_scene_posture(_palm_on_wall(2.2), robot, restarts=5)
