"""The library scenes sized to the G1 hold in MuJoCo with the default gains (2 s, no push).

These are the scenes whose G1 posture or contact frames were derived from the model (knees on
the shin, palms, the back of the hand, the ridge within the ankle's roll range); the analysis
predicts each feasible, and simulation agrees.
"""

from __future__ import annotations

import pytest

from balance.validate import Outcome, ValidationSettings, validate_scene
from scenes import load_library_scene

G1_SIZED = ("knees_confined_space", "ladder_hands_on_rungs", "hand_on_wall", "ridge_fig_3_3",
            "stairs_with_handrail", "one_foot_and_hand")


@pytest.mark.parametrize("name", G1_SIZED)
def test_g1_sized_library_scene_holds(name: str) -> None:
    """PASSED: never a failed QP, supports within 1 cm, the CoM within 1 cm of its target, and
    every contact carries at least its f_min (less 1 N) in simulation."""
    report = validate_scene(load_library_scene(name),
                            settings=ValidationSettings(duration=2.0))
    m = report.metrics
    assert report.outcome is Outcome.PASSED, (report.outcome, m.slip, m.com_error_max)
    assert m.qp_failures == 0 and m.slip_max < 0.01 and m.com_error_max < 0.01
    for contact, fmin in report.fmin.items():
        assert m.min_normal_force[contact] > fmin - 1.0, contact
