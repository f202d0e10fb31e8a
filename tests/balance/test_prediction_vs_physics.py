"""Prediction agrees with physics: CoM targets 2 cm inside the support polygon hold for 5 s with
a push; 2 cm outside they do not (the robot falls)."""

from __future__ import annotations

import pytest

from balance.sim.pushes import Push
from balance.validate import Outcome, ValidationSettings, validate_scene
from feasibility.support_polygon import compute_support_polygon
from scenes.to_stance import scene_to_stance
from tests.balance.g1_scenes import SOLE_X, flat_feet_scene


@pytest.mark.parametrize(("com_x", "inside"), [(SOLE_X[1] - 0.02, True),
                                               (SOLE_X[0] + 0.02, True),
                                               (SOLE_X[1] + 0.02, False)])
def test_com_inside_holds_and_outside_falls(com_x: float, inside: bool) -> None:
    """The polygon (ray shooting) puts the target +-2 cm from its boundary; inside targets pass
    5 s with a 1 N·s push, the outside target does not pass."""
    scene = flat_feet_scene(com_x)
    polygon = compute_support_polygon(scene_to_stance(scene), method="ray_shooting")
    assert polygon.signed_distance([com_x, 0.0]) == pytest.approx(0.02 if inside else -0.02,
                                                                  abs=1e-6)
    push = Push("torso_link", start=1.0, duration=0.1, impulse=[1.0, 0.0, 0.0])
    report = validate_scene(scene, settings=ValidationSettings(
        duration=5.0 if inside else 2.0, pushes=(push,)))
    if inside:
        assert report.outcome is Outcome.PASSED
        assert report.metrics.com_error_final < 0.005
    else:
        assert report.outcome in (Outcome.FELL, Outcome.SLIPPED, Outcome.QP_INFEASIBLE)
        assert report.metrics.fell
