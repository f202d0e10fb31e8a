"""Thesis 9.3 (V13), COMANOID strategy A on the G1: a palm on a strut holds the CoM beyond the toes.

The library scene ``hand-on-strut``: offline, the CoM lies outside the feet-only support polygon
(and the feet's hull) but inside the stance's; in MuJoCo the HMCB (confined-space hierarchy, the
scene's ``controller.levels``) holds it for 10 s.
"""

from __future__ import annotations

import dataclasses

import pytest

from balance.validate import Outcome, ValidationSettings, validate_scene
from scenes import load_library_scene
from scenes.evaluation import analyse


@pytest.fixture(scope="module")
def scene():
    return load_library_scene("hand_on_strut")


def test_the_com_is_beyond_the_feet_but_inside_the_stance_polygon(scene):
    """The CoM x = 0.16 m is 4 cm past the soles' front edge (0.12 m); the feet alone leave it
    outside their polygon, the palm puts it 5 cm inside the stance's."""
    assert scene.com[0] > 0.12 + 0.03
    feet = dataclasses.replace(scene, contacts=scene.contacts[:2])
    assert analyse(feet).com_margin.distance < -0.03
    assert analyse(scene).com_margin.distance > 0.04


def test_hmcb_holds_the_strut_stance_for_10_s(scene):
    """HMCB with the scene's levels (Support; CoM + Int; Posture): PASSED over 10 s, no QP
    failure, the CoM within 1.5 cm of its set point, the feet still (< 5 mm), every contact at
    least its f_min (less 1 N), and no task sacrificed."""
    report = validate_scene(scene, settings=ValidationSettings(duration=10.0, controller="hmcb"))
    m = report.metrics
    assert report.outcome is Outcome.PASSED, (report.outcome, m.slip, m.com_error_max)
    assert m.qp_failures == 0 and m.com_error_max < 0.015
    assert m.slip["left_foot"] < 0.005 and m.slip["right_foot"] < 0.005
    for contact, fmin in report.fmin.items():
        assert m.min_normal_force[contact] > fmin - 1.0, contact
    assert "hierarchy scene: support > com > posture" in " ".join(report.notes)
    assert not any(entry["sacrificed"] for entry in report.task_residuals.values())
