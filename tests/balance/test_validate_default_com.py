"""A scene without a CoM is validated at its most robust CoM (min sum 1/d_k, thesis 6.99)."""

from __future__ import annotations

import dataclasses

import numpy as np

from balance.posture.scene_posture import optimal_com_xy
from balance.robots import builtin_profile
from balance.robots.soles import scene_on_soles
from balance.validate import ValidationSettings, prepare_validation
from scenes.g1_samples import feet, hand_on_wall_scene


def test_validation_targets_the_optimal_com_on_the_robots_soles() -> None:
    """Staggered feet (the right one 8 cm ahead, fmin 20 N on the left), no CoM given: the
    controller's CoM set point is the minimiser of V_P over the slice of the robot-sole stance
    (to 3 mm, the posture's tolerance), ahead of the left foot's centre (x > 3.5 cm) and off the
    centre line toward the left foot (its fmin) and a note says so."""
    left, right = feet()
    right = dataclasses.replace(right, position=(0.08, -0.1, 0.0))
    left = dataclasses.replace(left, fmin=20.0)
    scene = dataclasses.replace(hand_on_wall_scene(), contacts=(left, right), com=None)
    prepared = prepare_validation(scene, ValidationSettings())
    best = optimal_com_xy(scene_on_soles(scene, builtin_profile("g1")))
    assert best[0] > 0.035 and best[1] > 0.0
    np.testing.assert_allclose(prepared.controller.com_target[:2], best, atol=3e-3)
    assert any("using the optimal CoM" in note for note in prepared.notes)


def test_symmetric_feet_give_the_centre() -> None:
    """Feet symmetric about y = 0 with the sole's x range: the optimal CoM has y = 0."""
    scene = dataclasses.replace(hand_on_wall_scene(), contacts=feet(), com=None)
    best = optimal_com_xy(scene)
    assert abs(best[1]) < 1e-9 and -0.05 < best[0] < 0.12
