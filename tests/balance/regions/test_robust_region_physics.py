"""The robust region against MuJoCo: the G1 on flat feet swings its CoM target sideways in x
(x_d = A sin(w t), |x_d''| <= A w^2). A swing that stays inside the robust region of its
acceleration bound holds under the MCB controller; one whose bound empties the robust region
(no CoM balances every acceleration it needs) falls.

The region bounds the CoM's actual acceleration; the controller tracks the moving target by
compliance alone (no acceleration feed-forward) and overshoots it, so the boundary between the
two cases is not sharp: a 0.03 m swing at 0.8 Hz, inside the robust region of its target's
bound, also fell in our runs (docs/regions.md)."""

from __future__ import annotations

import numpy as np
import pytest

from balance.validate import ValidationSettings, validate_scene
from feasibility.regions import AccelerationBox, robust_region
from scenes import load_scene_reference
from scenes.to_stance import scene_to_stance

DURATION = 3.0


def _swing(amplitude: float, hertz: float):
    omega = 2.0 * np.pi * hertz

    def schedule(t, controller):
        ramp = min(1.0, t / 0.5)
        controller.set_com_target([ramp * amplitude * np.sin(omega * t),
                                   controller.com_target[1], controller.com_target[2]])

    return schedule, amplitude * omega**2


@pytest.mark.parametrize(("amplitude", "hertz", "holds"), [(0.02, 0.5, True),
                                                           (0.06, 0.8, False)])
def test_a_swing_inside_the_robust_region_holds_and_one_outside_falls(amplitude, hertz, holds):
    scene = load_scene_reference("flat_double_support")
    schedule, peak = _swing(amplitude, hertz)
    box = AccelerationBox(np.array([-peak, 0.0, 0.0]), np.array([peak, 0.0, 0.0]))
    region = robust_region(scene_to_stance(scene), box, height=scene.com[2])
    path = np.column_stack([np.linspace(-amplitude, amplitude, 21), np.zeros(21)])
    inside = (not region.empty) and min(region.signed_distance(p) for p in path) > 0.0
    assert inside is holds
    report = validate_scene(scene, settings=ValidationSettings(duration=DURATION,
                                                               schedule=schedule))
    assert report.passed is holds, report.outcome
