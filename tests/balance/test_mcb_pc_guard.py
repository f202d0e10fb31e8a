"""MCB-PC's set point protection (ours): without it the passive mode walks the CoM out of the
support polygon and the G1 falls (the thesis's energy-tank robot fell there, 6.4.5); with it the
set point stops inside and the robot stands.

The stance: the G1 on both feet, pushed toward its left by 20 N at the pelvis (a scene load),
foot torques weighted up in Q_sup (1e-1 against 1e-3 for forces, the controller: block), the
left foot on a platform that goes 4.5 cm down and back in 3 s. With rotations weighted that
little, the Q-weighted mean support twist v_bar of one sinking foot is mostly a roll of the
stance about the right foot, which at the CoM's height 0.67 m is a lateral velocity toward the
sinking foot, 1.7 times its speed (tests/balance/control/test_pc_power_and_tanks.py). Against the
push (F_res,y < 0) that motion injects (p_y > 0), so the rule (6.91) follows it: measured, the
set point moves 10 cm left, the CoM reaches the polygon's left edge at 1.71 s and the robot falls
at 2.39 s. The guard (2 cm margin) stops the set point 5.3 cm left, 2 cm inside the polygon of
the feet and the push; the robot stands and the set point comes back on the up-motion.
"""

from __future__ import annotations

import pytest

from balance.control.mcb_pc_setup import PcSettings
from balance.validate import ValidationSettings, validate_scene
from scenes.g1_samples import flat_feet_scene
from scenes.load import scene_from_text
from scenes.save import scene_to_yaml

SCENE = scene_to_yaml(flat_feet_scene(0.02)) + """loads:
  - {name: push, point: [0.0, 0.0, 0.75], link: pelvis, wrench: [0.0, 20.0, 0.0, 0.0, 0.0, 0.0]}
controller:
  q_sup: [0.001, 0.001, 0.001, 0.1, 0.1, 0.1]
ground:
  - {contact: left_foot, kind: moving, amplitude: -0.045, period: 3.0, cycles: 1, start: 0.5}
"""


def _run(margin: float | None):
    settings = ValidationSettings(controller="mcb-pc", duration=4.0,
                                  pc=PcSettings(tanks=(0.0, 0.0, 0.0), polygon_margin=margin))
    return validate_scene(scene_from_text(SCENE, file="pushed.yaml"), settings=settings)


@pytest.fixture(scope="module")
def unguarded():
    return _run(None)


@pytest.fixture(scope="module")
def guarded():
    return _run(0.02)


def test_without_the_guard_the_set_point_walks_the_com_off_the_polygon(unguarded):
    pc = unguarded.energy["pc"]
    assert pc["set_point_offset_max"][1] > 0.09  # 10 cm toward the sinking foot
    assert pc["guard_steps"] == 0
    assert pc["polygon_edge_time"] is not None and pc["polygon_edge_time"] < 2.0
    assert any("support polygon's edge" in note for note in unguarded.notes)
    assert unguarded.metrics.fell
    assert pc["polygon_edge_time"] < unguarded.metrics.fall_time < 3.0


def test_the_guard_keeps_the_set_point_inside_and_prevents_the_fall(guarded):
    pc = guarded.energy["pc"]
    assert pc["guard_steps"] > 100
    assert 0.04 < pc["set_point_offset_max"][1] < 0.06  # stopped 2 cm inside the polygon
    assert pc["polygon_edge_time"] is None
    assert guarded.passed and not guarded.metrics.fell
    tr = guarded.trajectory
    assert abs(tr.com_target[-1, 1] - tr.com_target[0, 1]) < 5e-3  # back after the up-motion
