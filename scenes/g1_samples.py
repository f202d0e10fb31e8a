"""Sample scenes built in code: G1-scale versions of the thesis 6.1.3 experiments.

TORO's numbers are scaled by the mass ratio 33.34 / 76.4; the tests and bench/ share these.

Feet: the G1 sole rectangles (x in [-0.05, 0.12], y in [-0.025, 0.025] m) 0.2 m apart.
"""

from __future__ import annotations

import math

from scenes.contacts import (
    DEFAULT_PYRAMID,
    PointSceneContact,
    RectangleSceneContact,
    SceneContact,
)
from scenes.scene import Scene, SceneLoad

G1_MASS = 33.341142
SCALE = G1_MASS / 76.4
SOLE_X = (-0.05, 0.12)
SOLE_Y = (-0.025, 0.025)


def feet(*, fmin: float = 0.0, friction: float = 0.7) -> tuple[SceneContact, ...]:
    """Both feet flat on the ground at y = +-0.1 m."""
    return tuple(RectangleSceneContact(name=f"{side}_foot", link=f"{side}_foot",
                                       position=(0.0, y, 0.0), extent_x=SOLE_X, extent_y=SOLE_Y,
                                       friction=friction, pyramid=DEFAULT_PYRAMID,
                                       model="thesis", fmin=fmin)
                 for side, y in (("left", 0.1), ("right", -0.1)))


def flat_feet_scene(com_x: float) -> Scene:
    """Flat double support with the CoM at (com_x, 0, 0.66) m."""
    return Scene(name="g1-feet", contacts=feet(), mass=G1_MASS, com=(com_x, 0.0, 0.66),
                 robot="g1")


def hand_on_wall_scene() -> Scene:
    """Exp. 1: feet (fmin 50 N scaled) plus the right hand on a wall to the right.

    The hand is a frictionless point contact (3.44) with normal +y, fmin 20 N scaled.
    """
    hand = PointSceneContact(name="right_hand", link="right_hand",
                             position=(0.15, -0.33, 0.85), rpy=(-math.pi / 2, 0.0, 0.0),
                             friction=0.0, pyramid=DEFAULT_PYRAMID, fmin=20.0 * SCALE)
    return Scene(name="g1-hand-on-wall", contacts=(*feet(fmin=50.0 * SCALE, friction=0.5657),
                                                    hand),
                 mass=G1_MASS, com=(0.0, 0.0, 0.66), robot="g1")


def lift_box_scene() -> Scene:
    """Exp. 2: a box of 16 % of the robot's mass held in both hands 30 cm in front.

    Half its weight on each hand: two loads, each naming its hand.
    """
    half = 0.16 * G1_MASS * 9.81 / 2
    return Scene(name="g1-lift-box", contacts=feet(fmin=50.0 * SCALE, friction=0.5657),
                 mass=G1_MASS, com=(0.0, 0.0, 0.66), robot="g1",
                 loads=tuple(SceneLoad(name=f"box_{side}", point=(0.3, y, 0.8),
                                       link=f"{side}_hand",
                                       wrench=(0.0, 0.0, -half, 0.0, 0.0, 0.0))
                             for side, y in (("left", 0.1), ("right", -0.1))))


def hands_on_front_wall_scene() -> Scene:
    """8.2.2 (TORO in front of a wall), G1 scale.

    Feet (fmin 50 N scaled) and the backs of both hands as frictionless point contacts (3.44)
    on a wall 30 cm in front (normal -x), 85 cm up, fmin 0.
    """
    hands = tuple(PointSceneContact(name=f"{side}_hand", link=f"{side}_hand",
                                    position=(0.30, sign * 0.2, 0.85),
                                    rpy=(0.0, -math.pi / 2, 0.0), friction=0.0,
                                    pyramid=DEFAULT_PYRAMID, fmin=0.0)
                  for side, sign in (("left", 1.0), ("right", -1.0)))
    return Scene(name="g1-hands-on-front-wall",
                 contacts=(*feet(fmin=50.0 * SCALE, friction=0.5657), *hands),
                 mass=G1_MASS, com=(0.0, 0.0, 0.66), robot="g1")
